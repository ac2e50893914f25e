// Starts `hardhat node` (hardhat@2, pinned in package-lock.json) on a free 127.0.0.1 port, waits until it
// answers eth_chainId, then prints one line `READY http://127.0.0.1:PORT` and keeps running. It stops the
// node and exits when it gets SIGTERM/SIGINT or when its stdin closes (the test that started it is gone).
// Any failure to start prints `FAILED: …` and exits 1: the tests fail, they never skip.
// The node's own output (it lists publicly known dev keys) goes to $HAN_HARDHAT_LOG or nowhere.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const cli = path.join(root, 'node_modules', 'hardhat', 'internal', 'cli', 'cli.js');
const kStartMs = 120000;

function fail(msg) {
  console.log(`FAILED: ${msg}`);
  process.exit(1);
}

function freePort() {
  return new Promise((resolve, reject) => {
    const srv = net.createServer();
    srv.once('error', reject);
    srv.listen(0, '127.0.0.1', () => {
      const { port } = srv.address();
      srv.close(() => resolve(port));
    });
  });
}

async function answers(url) {
  try {
    const r = await fetch(url, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ jsonrpc: '2.0', id: 1, method: 'eth_chainId', params: [] }),
    });
    return (await r.json()).result !== undefined;
  } catch {
    return false;
  }
}

async function start() {
  const port = await freePort();
  const logFile = process.env.HAN_HARDHAT_LOG;
  const out = logFile ? fs.openSync(logFile, 'a') : 'ignore';
  const child = spawn(process.execPath,
                      [cli, '--config', path.join(here, 'hardhat.config.cjs'), 'node', '--hostname', '127.0.0.1',
                       '--port', String(port)],
                      { cwd: root, stdio: ['ignore', out, out] });
  let exited = null;
  child.on('exit', (code, signal) => { exited = signal || code; });
  const url = `http://127.0.0.1:${port}`;
  const deadline = Date.now() + kStartMs;
  while (Date.now() < deadline && exited === null) {
    if (await answers(url)) return { child, url };
    await new Promise((r) => setTimeout(r, 200));
  }
  child.kill('SIGKILL');
  return { error: exited === null ? `no answer on ${url} within ${kStartMs / 1000} s` : `hardhat exited (${exited})` };
}

if (!fs.existsSync(cli)) fail('node_modules/hardhat is missing (run npm ci at the repo root)');
let node = null;
for (let attempt = 0; attempt < 3 && !(node && node.child); ++attempt) node = await start();  // port races
if (!node.child) fail(node.error);

const stop = () => {
  node.child.kill('SIGTERM');
  setTimeout(() => node.child.kill('SIGKILL'), 3000).unref();
};
node.child.on('exit', () => process.exit(0));
process.on('SIGTERM', stop);
process.on('SIGINT', stop);
process.stdin.on('end', stop);
process.stdin.on('error', stop);
process.stdin.resume();
console.log(`READY ${node.url}`);
