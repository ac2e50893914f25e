// Shared by the HTTP end-to-end tests: a real `hanctl serve` on a free loopback port (port 0, the port
// read from its `listening on` line) with a temporary data dir and API keys made by `hanctl apikey create`,
// the database's row counts through the sqlite3 CLI, an independent RFC 9162 inclusion verifier, checks.
import { spawn, execFileSync } from "node:child_process";
import { createHash } from "node:crypto";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

export const ROOT = new URL("../..", import.meta.url).pathname;
export const WALK_CSV = path.join(ROOT, "robots/unitree_g1/samples/walk_0.5.csv");

let failures = 0;
export function check(cond, what) {
  if (cond) return;
  failures++;
  console.error(`FAIL: ${what}`);
}
export function finish(name) {
  if (failures) { console.error(`${name}: ${failures} check(s) failed`); process.exit(1); }
  console.log(`${name}: ok`);
}

/// The first `frames` rows of a CSV motion (short motions keep gate runs cheap).
export function csvFrames(csv, frames) {
  return csv.split("\n").filter((l) => l.trim()).slice(0, frames).join("\n") + "\n";
}

/// `prepare(dataDir)` runs first (e.g. to put an oracle keystore in place); `dataDir` reuses a folder; `db` is
/// a postgresql:// URI for `apikey create` and `serve --db` (instances sharing one registry).
export async function startGateway(hanctl, { env = {}, roles = ["ingest", "admin"], prepare, dataDir: reuse, db: dbUri } = {}) {
  const dataDir = reuse ?? fs.mkdtempSync(path.join(os.tmpdir(), "han_e2e_"));
  if (prepare) await prepare(dataDir);
  const fullEnv = { ...process.env, ...env };
  const dbArgs = dbUri ? ["--db", dbUri] : [];
  const keys = {}, keyList = [];  // keys: the first key of each role; keyList: every key, in order
  for (const role of roles) {
    const out = execFileSync(hanctl, ["apikey", "create", "--data-dir", dataDir, "--role", role, ...dbArgs], { env: fullEnv, stdio: ["ignore", "pipe", "pipe"] });
    const key = out.toString().trim();
    keys[role] ??= key;
    keyList.push({ role, key });
  }
  const proc = spawn(hanctl, ["serve", "--data-dir", dataDir, "--listen", "127.0.0.1:0", ...dbArgs], { env: fullEnv, stdio: ["ignore", "pipe", "pipe"] });
  let stderr = "", stdout = "";
  proc.stdout.on("data", (d) => { stdout += d; if (stdout.length > 1 << 20) stdout = stdout.slice(-65536); });
  proc.stderr.on("data", (d) => { stderr += d; if (stderr.length > 1 << 20) stderr = stderr.slice(-65536); });
  const exited = new Promise((resolve) => proc.on("exit", (code, signal) => resolve({ code, signal })));
  const { base, oracle } = await new Promise((resolve, reject) => {
    let out = "";
    const timer = setTimeout(() => reject(new Error(`serve did not become ready:\n${stderr}`)), 120000);
    proc.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/listening on (http:\/\/[0-9.]+:[0-9]+)/);
      const o = out.match(/oracle (0x[0-9a-fA-F]{40})/);
      if (m && o) { clearTimeout(timer); resolve({ base: m[1], oracle: o[1] }); }
    });
    proc.on("exit", () => { clearTimeout(timer); reject(new Error(`serve exited early:\n${stderr}`)); });
  });
  const db = dbUri ?? path.join(dataDir, "han-gateway", "registry.db");
  return {
    base, oracle, keys, keyList, dataDir, db, pid: proc.pid,
    stderr: () => stderr,
    exited,
    stdout: () => stdout,
    /// SIGTERM, then the exit status; the data dir is removed unless `keep`.
    async stop({ keep = false } = {}) {
      proc.kill("SIGTERM");
      const r = await exited;
      if (!keep) fs.rmSync(dataDir, { recursive: true, force: true });
      return r;
    },
  };
}

/// Row count of every table (sqlite3 CLI, read-only while the server runs).
export function rowCounts(db) {
  const sql = (q) => execFileSync("sqlite3", ["-readonly", db, q]).toString().trim();
  const tables = sql("SELECT name FROM sqlite_master WHERE type='table' ORDER BY name").split("\n").filter(Boolean);
  const out = {};
  for (const t of tables) out[t] = Number(sql(`SELECT count(*) FROM "${t}"`));
  return out;
}

export function metricValue(text, name) {
  const line = text.split("\n").find((l) => l.startsWith(name + " ") || l.startsWith(name + "{") && l.includes("} "));
  return line === undefined ? undefined : Number(line.split(" ").pop());
}

// RFC 9162 §2.1.3.2, written from the RFC alone (independent of the project's verifier).
const sha256 = (...parts) => createHash("sha256").update(Buffer.concat(parts)).digest();
const hex = (s) => Buffer.from(s.replace(/^0x/, ""), "hex");
export const leafHashOf = (digestHex) => "0x" + sha256(Buffer.from([0]), hex(digestHex)).toString("hex");
export function rootFromInclusion(index, size, leafHashHex, proofHex) {
  if (index >= size) throw new Error("index beyond size");
  let fn = BigInt(index), sn = BigInt(size - 1), r = hex(leafHashHex);
  for (const p of proofHex.map(hex)) {
    if (sn === 0n) throw new Error("proof too long");
    if ((fn & 1n) === 1n || fn === sn) {
      r = sha256(Buffer.from([1]), p, r);
      if ((fn & 1n) === 0n) while ((fn & 1n) === 0n && fn !== 0n) { fn >>= 1n; sn >>= 1n; }
    } else {
      r = sha256(Buffer.from([1]), r, p);
    }
    fn >>= 1n; sn >>= 1n;
  }
  if (sn !== 0n) throw new Error("proof too short");
  return "0x" + r.toString("hex");
}

/// RFC 9162 §2.1.4.2, written from the RFC alone: the [old root, new root] a consistency proof from size1 to
/// size2 (0 < size1 < size2) leads to, starting from the trusted old root.
export function rootsFromConsistency(size1, size2, root1Hex, proofHex) {
  if (!(size1 > 0 && size1 < size2) || proofHex.length === 0) throw new Error("not a consistency proof");
  const path = proofHex.map(hex);
  if ((size1 & (size1 - 1)) === 0) path.unshift(hex(root1Hex));
  let fn = BigInt(size1 - 1), sn = BigInt(size2 - 1);
  while ((fn & 1n) === 1n) { fn >>= 1n; sn >>= 1n; }
  let fr = path[0], sr = path[0];
  for (const c of path.slice(1)) {
    if (sn === 0n) throw new Error("proof too long");
    if ((fn & 1n) === 1n || fn === sn) {
      fr = sha256(Buffer.from([1]), c, fr);
      sr = sha256(Buffer.from([1]), c, sr);
      if ((fn & 1n) === 0n) while ((fn & 1n) === 0n && fn !== 0n) { fn >>= 1n; sn >>= 1n; }
    } else {
      sr = sha256(Buffer.from([1]), sr, c);
    }
    fn >>= 1n; sn >>= 1n;
  }
  if (sn !== 0n) throw new Error("proof too short");
  return ["0x" + fr.toString("hex"), "0x" + sr.toString("hex")];
}
