// Secret hygiene (issue 9): the end-to-end flow through the real `hanctl serve` with a known oracle
// private key (in a keystore made by ethers, not by the project), a known keystore password and known API
// keys, with errors provoked on purpose (unknown, near-miss and malformed API keys, bad bodies carrying a
// secret, a wrong keystore password for `serve` and `sign-typed`). Then every log line (the server's
// stdout and stderr), every HTTP answer (status line, headers, body), /metrics, every CLI output and every
// file written under the data dir (all but the keystore and the password file the test wrote) is searched
// for every secret: as text, as raw bytes, in hex (lower and upper case, with and without 0x) and in
// base64 (standard and URL-safe, at each of the three byte alignments). None may be found.
// A planted copy of each encoding is searched first, so a broken searcher fails the test.
// Failures name the secret and the place, never print a secret.
//   node tests/node/secret_hygiene_e2e.mjs HANCTL
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { Wallet, encryptKeystoreJsonSync } from "ethers";
import { call, gatewayDomain, signDeviceBinding, signEpisode } from "../../examples/han_client.mjs";
import { WALK_CSV, check, csvFrames, finish, startGateway } from "./gateway_fixture.mjs";

const hanctl = process.argv[2];

// Fixed, made up for this test only (never a real key): the private key, the keystore password, and a
// wrong password that must not leak either.
const PRIVATE_KEY = "0x5ec2e7c0ffee9a1b2c3d4e5f60718293a4b5c6d7e8f90a1b2c3d4e5f6a7b8c9d";
const PASSWORD = "hygiene-Passw0rd-7f3a9c2e";
const WRONG_PASSWORD = "hygiene-Wr0ng-b41d8e06";

// --- the searcher ------------------------------------------------------------------------------------
// Every form in which a secret's bytes could appear in text or in a binary file.
function b64Forms(bytes) {
  const out = [];
  for (let shift = 0; shift < 3; shift++) {
    const padded = Buffer.concat([Buffer.alloc(shift), bytes]);
    const b64 = padded.toString("base64");
    // Only the groups of 3 bytes that lie wholly inside the secret are the same whatever surrounds it.
    const first = Math.ceil(shift / 3), last = Math.floor((shift + bytes.length) / 3);
    const core = b64.slice(4 * first, 4 * last);
    out.push(core, core.replace(/\+/g, "-").replace(/\//g, "_"));
  }
  out.push(bytes.toString("base64"), bytes.toString("base64url"));
  return out;
}
function formsOf(bytes) {
  const hex = bytes.toString("hex");
  const text = [hex, hex.toUpperCase(), "0x" + hex, "0x" + hex.toUpperCase(), ...b64Forms(bytes)];
  return { text: [...new Set(text)], raw: bytes };
}
const keyBytes = Buffer.from(PRIVATE_KEY.slice(2), "hex");
const secrets = [
  { name: "oracle private key", forms: formsOf(keyBytes) },
  { name: "keystore password", forms: { ...formsOf(Buffer.from(PASSWORD)), text: [PASSWORD, ...formsOf(Buffer.from(PASSWORD)).text] } },
  { name: "wrong keystore password", forms: { ...formsOf(Buffer.from(WRONG_PASSWORD)), text: [WRONG_PASSWORD, ...formsOf(Buffer.from(WRONG_PASSWORD)).text] } },
];
function addSecretText(name, s) {
  const f = formsOf(Buffer.from(s));
  secrets.push({ name, forms: { ...f, text: [s, ...f.text] } });
}

/// The secrets found in `data` (a string or a Buffer): [{secret, form}].
function leaks(data) {
  const buf = Buffer.isBuffer(data) ? data : Buffer.from(String(data));
  const lower = buf.toString("latin1");
  const found = [];
  for (const s of secrets) {
    if (buf.includes(s.forms.raw)) found.push({ secret: s.name, form: "raw bytes" });
    for (const [i, t] of s.forms.text.entries()) {
      if (lower.includes(t)) found.push({ secret: s.name, form: `text form #${i}` });
    }
  }
  return found;
}
const places = [];  // [where, data]: everything the flow produced
const record = (where, data) => places.push([where, data]);

// --- the flow ----------------------------------------------------------------------------------------
const oracle = new Wallet(PRIVATE_KEY);
const keystoreJson = encryptKeystoreJsonSync({ address: oracle.address, privateKey: PRIVATE_KEY }, PASSWORD, { scrypt: { N: 16384 } });
let keystorePath, passwordPath;
const prepare = (dataDir) => {
  const priv = path.join(dataDir, "han-gateway");
  fs.mkdirSync(priv, { mode: 0o700 });
  keystorePath = path.join(priv, "oracle.keystore.json");
  passwordPath = path.join(priv, "oracle.password");
  fs.writeFileSync(keystorePath, keystoreJson, { mode: 0o600 });
  fs.writeFileSync(passwordPath, PASSWORD + "\n", { mode: 0o600 });
};

const cli = (where, args, opts = {}) => {
  const r = spawnSync(hanctl, args, { timeout: 120000, ...opts });
  record(`${where} stdout`, r.stdout ?? "");
  record(`${where} stderr`, r.stderr ?? "");
  return r;
};

const gw = await startGateway(hanctl, { roles: ["ingest", "indexer", "auditor", "admin"], prepare,
                                        env: { HAN_EPISODES_MAX_DURATION_S: "5" } });
const { base, dataDir } = gw;
check(gw.oracle === oracle.address, `serve signs with the prepared key (${gw.oracle} vs ${oracle.address})`);
for (const [i, { role, key }] of gw.keyList.entries()) addSecretText(`API key #${i} (${role})`, key);
const K = gw.keys;
const nearMiss = K.ingest.slice(0, -1) + (K.ingest.endsWith("0") ? "1" : "0");
addSecretText("near-miss API key", nearMiss);

async function send(what, method, p, { body, key, auth } = {}) {
  const headers = {};
  if (auth !== undefined) headers.authorization = auth;
  else if (key) headers.authorization = `Bearer ${key}`;
  if (body !== undefined) headers["content-type"] = "application/json";
  const res = await fetch(base + p, { method, headers, body: body === undefined ? undefined : typeof body === "string" ? body : JSON.stringify(body) });
  const text = await res.text();
  record(`${what}: ${method} ${p} → ${res.status}`, `${res.status} ${res.statusText}\n${[...res.headers].map(([k, v]) => `${k}: ${v}`).join("\n")}\n\n${text}`);
  return { status: res.status, text };
}

let dataFilesChecked = 0;
try {
  const domain = await gatewayDomain(base);
  const contributor = Wallet.createRandom(), device = Wallet.createRandom();
  const now = Math.floor(Date.now() / 1000);
  const bound = await send("bind", "POST", "/v1/devices", { body: await signDeviceBinding(domain, contributor, device.address, now), key: K.ingest });
  check(bound.status === 201, `bind a device → 201 (got ${bound.status})`);
  const csv = csvFrames(fs.readFileSync(WALK_CSV, "utf8"), 60);
  const episode = await signEpisode(domain, device, { contributor: contributor.address, task: "walk_forward", csv, fps: 30,
                                                      capturedAt: now, scores: { V1: 0.9, V2: 0.8, V3: 0.7 }, diversity: 0.5 });
  const accepted = await send("submit", "POST", "/v1/episodes", { body: episode, key: K.ingest });
  check(accepted.status === 201, `submit an episode → 201 (got ${accepted.status} ${accepted.text.slice(0, 200)})`);
  check((await send("replay", "POST", "/v1/episodes", { body: episode, key: K.ingest })).status === 200, "the same episode again → 200");
  check((await send("dry run", "POST", "/v1/validate", { body: { motionCsv: csv, fps: 30 }, key: K.auditor })).status === 200, "validate → 200");
  const cp = await send("checkpoint", "POST", "/v1/log/checkpoint", { key: K.admin });
  check(cp.status === 200 || cp.status === 201, `checkpoint → 200/201 (got ${cp.status})`);
  for (const p of ["/v1/log/checkpoint", `/v1/attestations/${episode.episodeHash}`, "/v1/log/entries?start=0&count=10",
                   "/v1/log/proof/inclusion?index=0&size=1", "/healthz", "/v1/validator"]) {
    check((await send("read", "GET", p)).status === 200, `GET ${p} → 200`);
  }
  const owner = contributor.address;
  await send("veHAN", "POST", "/v1/vehan/locks", { body: { eventId: "lock-1", owner, amount: "1000", unlockTime: now + 86400 * 60, at: now }, key: K.indexer });
  await send("veHAN read", "GET", `/v1/vehan/${owner}?at=${now}`, { key: K.indexer });

  // Errors on purpose: each is a 4xx, and none may echo what it was sent.
  const refusals = [
    ["unknown key", "POST", "/v1/episodes", { body: episode, key: "han_unknown_" + K.ingest.slice(4) }, 401],
    ["near-miss key", "POST", "/v1/episodes", { body: episode, key: nearMiss }, 401],
    ["key without Bearer", "POST", "/v1/episodes", { body: episode, auth: K.ingest }, 401],
    ["key in Basic auth", "POST", "/v1/episodes", { body: episode, auth: "Basic " + Buffer.from("u:" + K.ingest).toString("base64") }, 401],
    ["indexer key submits", "POST", "/v1/episodes", { body: episode, key: K.indexer }, 403],
    ["ingest key checkpoints", "POST", "/v1/log/checkpoint", { key: K.ingest }, 403],
    ["malformed JSON with the key in it", "POST", "/v1/episodes", { body: `{"apiKey": "${K.ingest}", "pw": "${PASSWORD}",`, key: K.ingest }, 400],
    ["a JSON string holding the password", "POST", "/v1/validate", { body: JSON.stringify(PASSWORD), key: K.auditor }, 400],
    ["bad motion", "POST", "/v1/validate", { body: { motionCsv: `${PASSWORD},${K.admin}\n`, fps: 30 }, key: K.auditor }, 400],
    ["bad device binding", "POST", "/v1/devices", { body: { typedData: { message: { device: PRIVATE_KEY } }, signature: PRIVATE_KEY }, key: K.ingest }, 400],
    ["bad veHAN amount", "POST", "/v1/vehan/locks", { body: { eventId: "x", owner, amount: PRIVATE_KEY, unlockTime: 1, at: now }, key: K.indexer }, 400],
  ];
  for (const [what, method, p, opts, status] of refusals) {
    const r = await send(what, method, p, opts);
    check(r.status === status, `${what} → ${status} (got ${r.status})`);
  }
  record("/metrics after the errors", (await send("metrics", "GET", "/metrics")).text);

  // The CLI on the same data: a wrong password refused, the right one signing.
  const wrongPw = path.join(os.tmpdir(), `han_hygiene_pw_${process.pid}`);
  fs.writeFileSync(wrongPw, WRONG_PASSWORD + "\n", { mode: 0o600 });
  const tdFile = path.join(os.tmpdir(), `han_hygiene_td_${process.pid}.json`);
  fs.writeFileSync(tdFile, JSON.stringify(JSON.parse(accepted.text).typedData));
  try {
    const bad = cli("sign-typed, wrong password", ["sign-typed", tdFile, "--keystore", keystorePath, "--password-file", wrongPw]);
    check(bad.status !== 0, "sign-typed with the wrong password fails");
    const good = cli("sign-typed", ["sign-typed", tdFile, "--keystore", keystorePath, "--password-file", passwordPath]);
    check(good.status === 0, `sign-typed with the right password works (${good.status})`);
    cli("hash-typed on the password file", ["hash-typed", passwordPath]);
    cli("hash-typed on the keystore", ["hash-typed", keystorePath]);
    cli("db check", ["db", "check", "--db", gw.db]);
    cli("audit", ["audit", "--db", gw.db]);
  } finally {
    fs.rmSync(wrongPw, { force: true });
    fs.rmSync(tdFile, { force: true });
  }
} finally {
  const stopped = await gw.stop({ keep: true });
  check(stopped.code === 0, `serve exits 0 on SIGTERM (${JSON.stringify(stopped)})`);
  record("serve stdout", gw.stdout());
  record("serve stderr (the JSON log)", gw.stderr());
}

// serve with a wrong password in its password file: it must refuse to start, and say so without secrets.
fs.writeFileSync(passwordPath, WRONG_PASSWORD + "\n", { mode: 0o600 });
const refused = cli("serve, wrong password", ["serve", "--data-dir", dataDir, "--listen", "127.0.0.1:0"], { timeout: 60000 });
check(refused.status !== 0 && refused.status !== null, `serve with a wrong password exits non-zero at once (status ${refused.status}, signal ${refused.signal})`);
check(refused.stderr.toString().length > 0, "serve with a wrong password says why");

// Every file the gateway wrote (the database and its -wal/-shm, anything else), not the two the test wrote.
const walk = (d) => fs.readdirSync(d, { withFileTypes: true }).flatMap((e) => e.isDirectory() ? walk(path.join(d, e.name)) : [path.join(d, e.name)]);
for (const f of walk(dataDir)) {
  if (f === keystorePath || f === passwordPath) continue;
  record(`file ${path.relative(dataDir, f)}`, fs.readFileSync(f));
  dataFilesChecked++;
}
fs.rmSync(dataDir, { recursive: true, force: true });
check(dataFilesChecked >= 1, `the data dir's files were searched (${dataFilesChecked})`);

// The searcher finds each planted form (so "none found" below means something).
for (const s of secrets) {
  for (const [i, t] of s.forms.text.entries()) check(leaks(`{"x":"..${t}.."}`).some((l) => l.secret === s.name), `planted ${s.name} text form #${i} is found`);
  check(leaks(Buffer.concat([Buffer.from("xx"), s.forms.raw, Buffer.from("yy")])).some((l) => l.secret === s.name), `planted raw ${s.name} is found`);
  check(leaks(`..${Buffer.concat([Buffer.from("a"), s.forms.raw]).toString("base64")}..`).some((l) => l.secret === s.name), `planted shifted base64 of ${s.name} is found`);
}

let bytesSearched = 0;
for (const [where, data] of places) {
  bytesSearched += Buffer.byteLength(data);
  for (const l of leaks(data)) check(false, `${l.secret} found (${l.form}) in ${where}`);
}
console.log(`searched ${places.length} outputs and files (${bytesSearched} bytes, ${dataFilesChecked} data files) for ${secrets.length} secrets`);
check(places.length > 40, "every answer, log and file was collected");
finish("secret_hygiene_e2e");
