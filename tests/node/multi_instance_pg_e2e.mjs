// Issue 10, must-show 2: three `hanctl serve` instances (own data dir each, the same oracle keystore and
// config) on one real PostgreSQL. 8 clients submit 300 distinct short walks, each to two different instances
// at once; one instance is killed with SIGKILL mid-run. Then, read through psql and through the API:
// exactly one attestation, one leaf and one signature per episode, every acknowledged answer in the log,
// checkpoints of the different instances consistent (one root per size, RFC 9162 consistency proofs
// verified independently and by `hanctl log verify`), `hanctl db check`, `log`, `audit` and `apikey` on the
// postgresql:// URI. An instance with another domain, ledger config or oracle key refuses to start.
//   HAN_PG_STATE_DIR=… node tests/node/multi_instance_pg_e2e.mjs HANCTL [EPISODES=300]
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { Wallet, verifyTypedData } from "ethers";
import { call, gatewayDomain, signDeviceBinding, signEpisode } from "../../examples/han_client.mjs";
import { WALK_CSV, check, csvFrames, finish, leafHashOf, rootFromInclusion, rootsFromConsistency, startGateway } from "./gateway_fixture.mjs";
import { pgFreshSchema, pgQuery, pgScalar } from "./pg_fixture.mjs";

const hanctl = process.argv[2];
const EPISODES = Number(process.argv[3] ?? 300), CLIENTS = 8, KILL_AFTER = Math.floor(EPISODES / 3);
const FRAMES = 36;  // a 1.2 s walk (the bands ask for ≥ 1 s tracked): a full gate run, cheap enough for 600 on 2 cores
const env = {
  HAN_SERVER_VALIDATOR_WORKERS: "1", HAN_SERVER_IO_THREADS: "1", HAN_SERVER_CHECKPOINT_INTERVAL_S: "1",
  HAN_SERVER_QUEUE_PER_KEY: "64", HAN_SERVER_QUEUE_CAPACITY: "64", HAN_SERVER_RATE_PER_S: "100000", HAN_SERVER_RATE_BURST: "100000",
};
const pg = pgFreshSchema("multi");
const db = pg.uri;
const hanctlRun = (args, extraEnv = {}) => spawnSync(hanctl, args, { env: { ...process.env, ...env, ...extraEnv }, timeout: 120000 });
const signerOf = (td, sig) => { const { EIP712Domain, ...types } = td.types; return verifyTypedData(td.domain, types, td.message, sig); };

// The first instance creates the schema, the (development) oracle keystore and the API keys; the others get
// a copy of its keystore and password in their own data dir.
const first = await startGateway(hanctl, { env, db, roles: ["ingest", "admin"] });
const keyDir = path.join(first.dataDir, "han-gateway");
const withSameKey = (dir) => {
  fs.mkdirSync(path.join(dir, "han-gateway"), { mode: 0o700 });
  for (const f of ["oracle.keystore.json", "oracle.password"]) {
    fs.copyFileSync(path.join(keyDir, f), path.join(dir, "han-gateway", f));
    fs.chmodSync(path.join(dir, "han-gateway", f), 0o600);
  }
};
const gws = [first];
const stopped = new Set();
try {
  refusedStarts(withSameKey);
  for (let i = 1; i < 3; i++) gws.push(await startGateway(hanctl, { env, db, roles: [], prepare: withSameKey }));
  check(gws.every((g) => g.oracle === first.oracle), "the three instances sign with one oracle key");
  const { ingest, admin } = first.keys;
  const domain = await gatewayDomain(first.base);

  // 8 contributors, each binding its device through a different instance (the binding is in the shared DB).
  const now = Math.floor(Date.now() / 1000);
  const people = Array.from({ length: CLIENTS }, () => ({ contributor: Wallet.createRandom(), device: Wallet.createRandom() }));
  for (const [c, p] of people.entries()) {
    const r = await call(gws[c % 3].base, "POST", "/v1/devices", { body: await signDeviceBinding(domain, p.contributor, p.device.address, now), key: ingest });
    check(r.status === 201, `device ${c} bound through instance ${c % 3} (${r.status} ${r.text.slice(0, 200)})`);
  }
  const walk = csvFrames(fs.readFileSync(WALK_CSV, "utf8"), FRAMES);
  const episodes = [];
  for (let i = 0; i < EPISODES; i++) {
    const p = people[i % CLIENTS];
    episodes.push(JSON.stringify(await signEpisode(domain, p.device, {
      contributor: p.contributor.address, task: "walk_forward", csv: movedBy(walk, i), fps: 30, capturedAt: now,
      scores: { V1: 0.9, V2: 0.8, V3: 0.7 }, diversity: 0.5,
    })));
  }
  const hashes = episodes.map((e) => JSON.parse(e).episodeHash);
  check(new Set(hashes).size === EPISODES, "the episodes are distinct");

  const run = await submitAll(episodes, ingest);
  const answers = run.answers;
  const final = await finalCheckpoints(admin);
  checkAnswers(answers, hashes);
  checkDatabase(hashes, answers);
  await checkApi(hashes, answers, final);
  await checkCheckpoints(run.samples.concat(final));
  checkCli(answers, final);
  await checkApiKeyRevoke();
  check(run.killedSignal === "SIGKILL", `instance 2 was killed mid-run (${run.killedSignal})`);
} finally {
  for (const [i, g] of gws.entries()) {
    if (stopped.has(i)) { fs.rmSync(g.dataDir, { recursive: true, force: true }); continue; }
    const { code } = await g.stop();
    check(code === 0, `instance ${i} exits 0 on SIGTERM (got ${code})`);
  }
  pg.drop();
}
finish("multi_instance_pg_e2e");

// Root x of the first frame moved by i nm: another motion (another episodeHash), the same walk.
function movedBy(csv, i) {
  const comma = csv.indexOf(",");
  return String(Number(csv.slice(0, comma)) + i * 1e-9) + csv.slice(comma);
}

// The database pins the domain, the ledger config and the oracle key: each difference refuses to start.
function refusedStarts(sameKey) {
  const tried = [
    ["another chainId", { HAN_DOMAIN_CHAIN_ID: "1" }, sameKey, "domain_mismatch"],
    ["another verifyingContract", { HAN_DOMAIN_VERIFYING_CONTRACT: "0x00000000000000000000000000000000000000aa" }, sameKey, "domain_mismatch"],
    ["another base capacity", { HAN_LEDGER_BASE_CAPACITY: "50" }, sameKey, "ledger_config_mismatch"],
    ["another oracle key", {}, () => {}, "oracle_key_mismatch"],
  ];
  const before = pgScalar(db, "SELECT count(*) || ':' || string_agg(key || '=' || value, ',' ORDER BY key) FROM meta");
  for (const [what, extra, prepare, code] of tried) {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), "han_refused_"));
    prepare(dir);
    const r = hanctlRun(["serve", "--data-dir", dir, "--listen", "127.0.0.1:0", "--db", db], extra);
    check(r.status === 2 && r.stderr.toString().includes(code) && !r.stdout.toString().includes("listening"),
          `an instance with ${what} refuses to start with ${code} (exit ${r.status}: ${r.stderr.toString().slice(0, 300)})`);
    fs.rmSync(dir, { recursive: true, force: true });
  }
  check(pgScalar(db, "SELECT count(*) || ':' || string_agg(key || '=' || value, ',' ORDER BY key) FROM meta") === before,
        "a refused instance changes none of the pinned values");
}

// An idempotent request to a live instance, again once when a pooled keep-alive connection was closed by the
// server's idle timeout just as it was reused (what any HTTP client does for a GET).
async function ask(base, method, route, opts) {
  try {
    return await call(base, method, route, opts);
  } catch {
    return call(base, method, route, opts);
  }
}

// One POST; status 0 when the connection failed (the instance was killed under it).
async function post(base, body, key) {
  try {
    return await call(base, "POST", "/v1/episodes", { body, key });
  } catch {
    return { status: 0 };
  }
}

// 8 clients; each episode to two different live instances at once (429/503/killed: that copy again to the
// next live instance, as a load balancer would). After KILL_AFTER acknowledged episodes instance 2 gets
// SIGKILL. A sampler reads every live instance's newest checkpoint meanwhile.
async function submitAll(bodies, key) {
  const answers = bodies.map(() => []);  // per episode: {instance, status, body}
  const live = [0, 1, 2];
  let next = 0, acked = 0, killedSignal = null, done = false;
  const samples = [];
  const sampler = (async () => {
    while (!done) {
      for (const i of [...live]) {
        const r = await call(gws[i].base, "GET", "/v1/log/checkpoint").catch(() => null);
        if (r?.status === 200) samples.push({ instance: i, ...r.body });
      }
      await new Promise((res) => setTimeout(res, 300));
    }
  })();
  const copy = async (e, instance) => {
    for (let attempt = 0; attempt < 50; attempt++) {
      const target = live.includes(instance) ? instance : live[(e + attempt) % live.length];
      const r = await post(gws[target].base, bodies[e], key);
      if (r.status === 201 || r.status === 200 || (r.status >= 400 && r.status < 500 && r.status !== 429)) {
        answers[e].push({ instance: target, status: r.status, body: r.body });
        return r.status;
      }
      answers[e].push({ instance: target, status: r.status, body: null });
      instance = live[(live.indexOf(target) + 1) % live.length];
      await new Promise((res) => setTimeout(res, 100));
    }
    return 0;
  };
  const client = async () => {
    for (let e; (e = next++) < bodies.length;) {
      const a = live[e % live.length], b = live[(e + 1) % live.length];
      const got = await Promise.all([copy(e, a), copy(e, b)]);
      if (got.includes(201) && ++acked === KILL_AFTER) {
        const victim = gws[2];
        live.splice(live.indexOf(2), 1);
        stopped.add(2);
        process.kill(victim.pid, "SIGKILL");
        killedSignal = (await victim.exited).signal;
      }
    }
  };
  await Promise.all(Array.from({ length: CLIENTS }, client));
  done = true;
  await sampler;
  return { answers, samples, killedSignal };
}

// A checkpoint of the final tree asked of both live instances: the same one (the second finds the first's).
async function finalCheckpoints(adminKey) {
  const out = [];
  for (const i of [0, 1]) {
    const r = await ask(gws[i].base, "POST", "/v1/log/checkpoint", { key: adminKey });
    check(r.status === 200 || r.status === 201, `POST /v1/log/checkpoint on instance ${i} (${r.status} ${r.text.slice(0, 200)})`);
    out.push({ instance: i, ...r.body });
  }
  check(out[0].treeSize === EPISODES && out[1].treeSize === EPISODES && out[0].digest === out[1].digest,
        `both instances sign one checkpoint of the final tree (${out[0].treeSize}, ${out[1].treeSize})`);
  return out;
}

function isAck(a) { return a.status === 201 || a.status === 200; }

// Per episode: at most one 201, every acknowledgement the same attestation; both copies acknowledged
// unless one went to the killed instance.
function checkAnswers(answers, hashes) {
  let created = 0, bothAcked = 0;
  for (const [e, list] of answers.entries()) {
    const acks = list.filter(isAck);
    const c = acks.filter((a) => a.status === 201).length;
    created += c;
    if (acks.length >= 2) bothAcked++;
    check(acks.length >= 1, `episode ${e} acknowledged (${list.map((a) => a.status).join(",")})`);
    check(c <= 1, `episode ${e}: at most one 201 (${list.map((a) => a.status).join(",")})`);
    const same = acks.every((a) => a.body.digest === acks[0].body.digest && a.body.logIndex === acks[0].body.logIndex &&
                                   JSON.stringify(a.body.signatures) === JSON.stringify(acks[0].body.signatures));
    check(same, `episode ${e}: every acknowledgement carries the same attestation, signature and log index`);
    check(acks[0]?.body.typedData.message.episodeHash === hashes[e], `episode ${e}: the attestation is of its episodeHash`);
    check(list.every((a) => isAck(a) || a.status === 0 || a.status === 429 || a.status === 503),
          `episode ${e}: no error answer (${JSON.stringify(list.filter((a) => !isAck(a)).map((a) => a.status))})`);
  }
  console.log(`answers: ${created} created (201), ${bothAcked} of ${hashes.length} episodes acknowledged by both instances`);
  check(created >= hashes.length - CLIENTS * 2, `nearly every episode got its 201 (${created}; only the killed instance's can be missing)`);
  check(bothAcked >= hashes.length - CLIENTS * 4, `both copies acknowledged apart from the kill (${bothAcked})`);
}

// psql, no project code: one episode, attestation, leaf and signing record per episode; one 65-byte
// signature each, the one the signing record kept and the one the clients were given; leaves 0..N-1.
function checkDatabase(hashes, answers) {
  const n = (sql) => Number(pgScalar(db, sql));
  check(n("SELECT count(*) FROM episodes WHERE status = 'accepted'") === EPISODES, "one accepted episode row per episode");
  check(n("SELECT count(DISTINCT episode_hash) FROM attestations") === EPISODES && n("SELECT count(*) FROM attestations") === EPISODES,
        "one attestation per episode");
  check(n("SELECT count(*) FROM log_leaves") === EPISODES && n("SELECT max(idx) FROM log_leaves") === EPISODES - 1,
        "one leaf per episode, indices 0..N-1 without gaps");
  check(n("SELECT count(*) FROM attestations a JOIN log_leaves l ON l.idx = a.log_index AND l.digest = a.digest") === EPISODES,
        "each attestation's digest is its leaf");
  check(n("SELECT count(*) FROM signing_record WHERE kind = 'attestation'") === EPISODES, "one signing record per episode");
  check(n("SELECT count(*) FROM attestations WHERE octet_length(signatures) <> 65") === 0, "one 65-byte signature per attestation");
  check(n(`SELECT count(*) FROM attestations a JOIN signing_record s ON s.kind = 'attestation' AND s.subject = a.episode_hash
           AND s.digest = a.digest AND s.signatures = a.signatures`) === EPISODES, "the signature stored is the one recorded before signing");
  const stored = new Map(pgQuery(db, "SELECT encode(episode_hash, 'hex'), encode(signatures, 'hex'), log_index FROM attestations")
    .map(([h, s, i]) => ["0x" + h, { sig: "0x" + s, index: Number(i) }]));
  const mismatched = hashes.filter((h, e) => answers[e].filter(isAck).some((a) =>
    stored.get(h)?.sig !== a.body.signatures[0].toLowerCase() || stored.get(h)?.index !== a.body.logIndex));
  check(mismatched.length === 0, `every answer's signature and index is the stored one (${mismatched.length} differ)`);
  check(n("SELECT count(*) FROM eligibility") === EPISODES, "one eligibility record per episode");
}

// Through the API of each live instance: every episode's attestation, signed by the oracle (ethers), its
// inclusion proof leading to the newest checkpoint's root (independent verifier); the log's entries hold
// every acknowledged (index, digest).
async function checkApi(hashes, answers, final) {
  for (const i of [0, 1]) {
    const entries = [];
    for (let start = 0; start < EPISODES; start += 1000) {
      entries.push(...(await ask(gws[i].base, "GET", `/v1/log/entries?start=${start}&count=1000`)).body.entries);
    }
    const lost = answers.flat().filter((a) => isAck(a) && entries[a.body.logIndex]?.digest !== a.body.digest);
    check(entries.length === EPISODES && lost.length === 0, `instance ${i}: every acknowledged attestation is in the log (${lost.length} missing)`);
  }
  let bad = 0;
  for (const [e, h] of hashes.entries()) {
    const r = await ask(gws[e % 2].base, "GET", `/v1/attestations/${h}`);
    const p = r.body?.inclusionProof;
    const ok = r.status === 200 && signerOf(r.body.typedData, r.body.signatures[0]) === first.oracle && r.body.signatures.length === 1 &&
      p.tree_size === EPISODES && p.root === final[0].rootHash && p.leaf_hash === leafHashOf(r.body.digest) &&
      rootFromInclusion(p.leaf_index, p.tree_size, p.leaf_hash, p.proof) === final[0].rootHash;
    if (!ok) bad++;
  }
  check(bad === 0, `every attestation served, signed by the oracle, provably in the final tree (${bad} not)`);
}

// Checkpoints seen on different instances: signed by the oracle, one per size (same root, same digest),
// and each consecutive pair consistent (a proof from the other instance, verified independently).
async function checkCheckpoints(samples) {
  const bySize = new Map();
  for (const s of samples) {
    check(signerOf(s.typedData, s.signatures[0]) === first.oracle && s.typedData.message.rootHash === s.rootHash,
          `checkpoint ${s.treeSize} from instance ${s.instance} is signed by the oracle`);
    const seen = bySize.get(s.treeSize);
    if (seen) check(seen.digest === s.digest && seen.rootHash === s.rootHash, `one checkpoint for size ${s.treeSize} (instances ${seen.instance}, ${s.instance})`);
    else bySize.set(s.treeSize, s);
  }
  const sizes = [...bySize.keys()].sort((a, b) => a - b).filter((s) => s > 0);
  const instances = new Set(samples.map((s) => s.instance));
  console.log(`checkpoints: ${samples.length} read from instances ${[...instances]}, ${sizes.length} distinct sizes`);
  check(sizes.length >= 3 && instances.size === 3, "checkpoints of several sizes read from all three instances");
  for (let k = 0; k + 1 < sizes.length; k++) {
    const a = bySize.get(sizes[k]), b = bySize.get(sizes[k + 1]);
    const from = [0, 1].find((i) => i !== a.instance) ?? 0;
    const p = (await ask(gws[from].base, "GET", `/v1/log/proof/consistency?from=${a.treeSize}&to=${b.treeSize}`)).body;
    const [r1, r2] = rootsFromConsistency(a.treeSize, b.treeSize, a.rootHash, p.proof);
    check(r1 === a.rootHash && r2 === b.rootHash, `checkpoints ${a.treeSize} (instance ${a.instance}) → ${b.treeSize} (instance ${b.instance}) are consistent`);
    if (k % 10 === 0 || k + 2 === sizes.length) verifyWithHanctl(p, a, b);
  }
}

function tmpJson(name, value) {
  const f = path.join(first.dataDir, name);
  fs.writeFileSync(f, JSON.stringify(value));
  return f;
}

// The project's verifier on the same proof, trusting only the two signed checkpoints.
function verifyWithHanctl(proof, a, b) {
  const served = (c) => ({ typedData: c.typedData, signatures: c.signatures });  // as GET /v1/log/checkpoint gave it
  const args = ["log", "verify", "--proof", tmpJson("consistency.json", proof), "--checkpoint", tmpJson("cp_a.json", served(a)),
                "--checkpoint", tmpJson("cp_b.json", served(b)), "--signer", first.oracle, "--db", db];
  const r = hanctlRun(args);
  check(r.status === 0 && r.stdout.toString().trim() === "ok", `hanctl log verify: ${a.treeSize} → ${b.treeSize} (${r.stderr})`);
}

// hanctl on the postgresql:// URI, read while two instances still serve.
function checkCli(answers, final) {
  const acked = answers.flat().filter(isAck).map((a) => `${a.body.logIndex} ${a.body.typedData.message.episodeHash}`);
  const ackedFile = path.join(first.dataDir, "acked.txt");
  fs.writeFileSync(ackedFile, acked.join("\n") + "\n");
  const dbCheck = hanctlRun(["db", "check", "--db", db, "--acked", ackedFile]);
  check(dbCheck.status === 0 && dbCheck.stdout.toString().includes(`log size ${EPISODES}`),
        `hanctl db check --db URI --acked: every acknowledged episode at its index (${dbCheck.stdout}${dbCheck.stderr})`);
  const root = hanctlRun(["log", "root", "--db", db]);
  const rootDoc = root.status === 0 ? JSON.parse(root.stdout.toString()) : {};
  check(rootDoc.tree_size === EPISODES && rootDoc.root === final[0].rootHash, `hanctl log root --db URI is the final checkpoint's root (${root.stderr})`);
  const prove = hanctlRun(["log", "prove", "--db", db, "--index", "7", "--size", String(EPISODES)]);
  check(prove.status === 0, `hanctl log prove --db URI (${prove.stderr})`);
  const verify = hanctlRun(["log", "verify", "--proof", tmpJson("inclusion.json", JSON.parse(prove.stdout.toString() || "{}")),
                            "--checkpoint", tmpJson("final.json", { typedData: final[0].typedData, signatures: final[0].signatures }),
                            "--signer", first.oracle, "--db", db]);
  check(verify.status === 0, `hanctl log verify: leaf 7 in the final checkpoint (${verify.stderr})`);
  const audit = hanctlRun(["audit", "--db", db, "--oracles", first.oracle, "--quorum", "1", "--json"]);
  const report = audit.status === 0 ? JSON.parse(audit.stdout.toString()) : {};
  check(report.ok === true && report.entries === EPISODES && report.checkpoints >= 3,
        `hanctl audit --db URI reconciles (${audit.status}: ${audit.stdout.toString().slice(0, 300)}${audit.stderr})`);
  const stranger = Wallet.createRandom().address;
  const wrong = hanctlRun(["audit", "--db", db, "--oracles", stranger, "--quorum", "1"]);
  check(wrong.status === 1, `hanctl audit --db URI with another oracle set finds drift (exit ${wrong.status})`);
}

// apikey create/revoke --db: a key made through one data dir works on every instance, and its revocation too.
async function checkApiKeyRevoke() {
  const made = hanctlRun(["apikey", "create", "--data-dir", gws[1].dataDir, "--db", db, "--role", "auditor", "--id", "shared-auditor"]);
  const key = made.stdout.toString().trim();
  check(made.status === 0 && key.startsWith("han_"), `hanctl apikey create --db URI (${made.stderr})`);
  const who = "/v1/eligibility/" + Wallet.createRandom().address;
  const before = await ask(gws[0].base, "GET", who, { key });
  check(before.status === 200, `the key made through instance 1's data dir works on instance 0 (${before.status})`);
  const revoked = hanctlRun(["apikey", "revoke", "--data-dir", gws[0].dataDir, "--db", db, "--id", "shared-auditor"]);
  check(revoked.status === 0, `hanctl apikey revoke --db URI (${revoked.stderr})`);
  const after = await ask(gws[1].base, "GET", who, { key });
  check(after.status === 401, `the revoked key is refused by instance 1 (${after.status})`);
}
