// Compiles contracts_abi/src/**/*.sol with solc-js (pinned in package-lock.json) and writes, per contract,
// <Name>.abi.json (the solc ABI JSON) and <Name>.bin (deployment bytecode, 0x-hex) beside its source's
// folder in contracts_abi/ (src/test/X.sol → contracts_abi/test/X.*).
//   node tests/chain/build_contracts.mjs            rewrite the committed files
//   node tests/chain/build_contracts.mjs --check    exit 1 naming every file that differs from a fresh build
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const srcDir = path.join(root, 'contracts_abi', 'src');
let solc;
try {
  solc = require(path.join(root, 'node_modules', 'solc'));
} catch (e) {
  console.error('build_contracts: FAILED: node_modules/solc is missing (run npm ci at the repo root)');
  process.exit(1);
}

function sources(dir, rel = '') {
  const out = {};
  for (const name of fs.readdirSync(dir).sort()) {
    const full = path.join(dir, name);
    const key = rel ? `${rel}/${name}` : name;
    if (fs.statSync(full).isDirectory()) Object.assign(out, sources(full, key));
    else if (name.endsWith('.sol')) out[key] = { content: fs.readFileSync(full, 'utf8') };
  }
  return out;
}

const input = {
  language: 'Solidity',
  sources: sources(srcDir),
  settings: {
    optimizer: { enabled: true, runs: 200 },
    evmVersion: 'cancun',
    outputSelection: { '*': { '*': ['abi', 'evm.bytecode.object'] } },
  },
};
const output = JSON.parse(solc.compile(JSON.stringify(input)));
// Warnings fail the build too: the committed contracts compile clean.
const errors = output.errors || [];
for (const e of output.errors || []) console.error(e.formattedMessage);
if (errors.length) process.exit(1);

const files = {};
for (const [file, contracts] of Object.entries(output.contracts)) {
  const dir = path.join(root, 'contracts_abi', path.dirname(file));
  for (const [name, c] of Object.entries(contracts)) {
    if (c.evm.bytecode.object === '') continue;  // interfaces
    files[path.join(dir, `${name}.abi.json`)] = JSON.stringify(c.abi, null, 2) + '\n';
    files[path.join(dir, `${name}.bin`)] = '0x' + c.evm.bytecode.object + '\n';
  }
}

const check = process.argv.includes('--check');
let differ = 0;
// A committed ABI or bytecode that no source produces any more is drift too.
function committed(dir) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((d) => {
    const full = path.join(dir, d.name);
    if (d.isDirectory()) return full === srcDir ? [] : committed(full);
    return /\.(abi\.json|bin)$/.test(d.name) ? [full] : [];
  });
}
for (const file of committed(path.join(root, 'contracts_abi'))) {
  if (!(file in files)) {
    console.error(`build_contracts: ${path.relative(root, file)} has no source contract`);
    ++differ;
  }
}
for (const [file, text] of Object.entries(files)) {
  const rel = path.relative(root, file);
  if (check) {
    const have = fs.existsSync(file) ? fs.readFileSync(file, 'utf8') : null;
    if (have !== text) {
      console.error(`build_contracts: ${rel} ${have === null ? 'is missing' : 'differs from a fresh build'}`);
      ++differ;
    }
  } else {
    fs.mkdirSync(path.dirname(file), { recursive: true });
    fs.writeFileSync(file, text);
  }
}
console.log(`build_contracts: solc ${solc.version()}, ${Object.keys(files).length / 2} contracts` +
            (check ? (differ ? `, ${differ} files differ` : ', committed files match') : ', written'));
process.exit(differ ? 1 : 0);
