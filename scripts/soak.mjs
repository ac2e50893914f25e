// The soak (issue 9, docs/soak.md), run by scripts/soak.sh: a real `hanctl serve` under mixed traffic at
// and beyond its capacity for DURATION seconds. Prints the resident-memory bound at the start, samples
// memory and open descriptors every 10 s, and fails when: memory exceeds the bound; descriptors do not
// come back to their idle count; any answer is a 5xx other than 503, or a status the request cannot get;
// an episode answered 201 is not in the log under a signed checkpoint; the server does not exit 0 on
// SIGTERM; `hanctl audit --db` does not pass afterwards.
//   node scripts/soak.mjs HANCTL DURATION_S
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import net from "node:net";
import { Wallet } from "ethers";
import { call, gatewayDomain, signDeviceBinding, signEpisode } from "../examples/han_client.mjs";
import { WALK_CSV, check, csvFrames, finish, rootFromInclusion, startGateway } from "../tests/node/gateway_fixture.mjs";

const hanctl = process.argv[2];
const durationS = Number(process.argv[3] ?? 600);
const LIMITS = { workers: 2, queue: 4, perKey: 2, maxBody: 1 << 20, readTimeoutMs: 2000 };
const gw = await startGateway(hanctl, {
  env: {
    HAN_SERVER_VALIDATOR_WORKERS: String(LIMITS.workers), HAN_SERVER_QUEUE_CAPACITY: String(LIMITS.queue),
    HAN_SERVER_QUEUE_PER_KEY: String(LIMITS.perKey), HAN_SERVER_MAX_BODY_BYTES: String(LIMITS.maxBody),
    HAN_SERVER_READ_TIMEOUT_MS: String(LIMITS.readTimeoutMs), HAN_SERVER_CHECKPOINT_INTERVAL_S: "10",
    HAN_EPISODES_MAX_DURATION_S: "5",
  },
  roles: ["ingest", "ingest", "ingest", "ingest", "ingest", "ingest", "indexer", "admin"],
});
const { base } = gw;
const status = (field) => Number(fs.readFileSync(`/proc/${gw.pid}/status`, "utf8").match(new RegExp(`${field}:\\s+(\\d+)`))[1]);
const fds = () => fs.readdirSync(`/proc/${gw.pid}/fd`).length;
const fdTargets = () => fs.readdirSync(`/proc/${gw.pid}/fd`).map((n) => {
  try { return fs.readlinkSync(`/proc/${gw.pid}/fd/${n}`).replace(/\[\d+\]$/, "[…]"); } catch { return "gone"; }
});
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const tally = new Map();  // "kind status" → count
const count = (kind, s) => tally.set(`${kind} ${s}`, (tally.get(`${kind} ${s}`) ?? 0) + 1);
const bad = [];           // unexpected answers (first 20 kept)
// A request whose connection fails is an answer too ("network": a kept-alive connection the server
// dropped as idle just as the client reused it), tallied, so that one reset never ends the soak.
const send = (...args) => call(...args).catch((e) => ({ status: "network", text: String(e?.cause?.code ?? e) }));
const expect = (kind, r, allowed) => {
  count(kind, r.status === "network" ? `network ${r.text}` : r.status);
  if (!allowed.includes(r.status) && bad.length < 20) bad.push(`${kind}: ${r.status} ${r.text?.slice(0, 200)}`);
};

let stopAt = 0;
const accepted = [];      // episodeHash of every 201
try {
  const domain = await gatewayDomain(base);
  const contributor = Wallet.createRandom(), device = Wallet.createRandom();
  const now = Math.floor(Date.now() / 1000);
  await call(base, "POST", "/v1/devices", { body: await signDeviceBinding(domain, contributor, device.address, now), key: gw.keys.ingest });
  const rows45 = csvFrames(fs.readFileSync(WALK_CSV, "utf8"), 45).split("\n");
  let serial = 0;
  // A distinct 1.5 s motion each time: the walk with its first root x moved by `serial` nanometres.
  const nextEpisode = () => {
    const rows = [...rows45], first = rows[0].split(",");
    first[0] = String(Number(first[0]) + ++serial * 1e-9);
    rows[0] = first.join(",");
    return signEpisode(domain, device, { contributor: contributor.address, task: "walk_forward", csv: rows.join("\n"), fps: 30,
                                         capturedAt: Math.floor(Date.now() / 1000), scores: { V1: 0.9, V2: 0.8, V3: 0.7 }, diversity: 0.5 });
  };
  const ingestKeys = gw.keyList.filter((k) => k.role === "ingest").map((k) => k.key);

  // First episode: the replayer needs one.
  const warm = await nextEpisode();
  const w = await send(base, "POST", "/v1/episodes", { body: warm, key: ingestKeys[0] });
  check(w.status === 201, `warm-up episode → 201 (${w.status} ${w.text.slice(0, 200)})`);
  if (w.status === 201) accepted.push(warm.episodeHash);
  const running = () => Date.now() < stopAt;

  // Beyond capacity: 12 submitters on 6 keys (2 jobs each: 12) against 2 workers + a queue of 4.
  const submitter = async (i) => {
    while (running()) {
      const ep = await nextEpisode();
      const r = await send(base, "POST", "/v1/episodes", { body: ep, key: ingestKeys[i % ingestKeys.length] });
      expect("submit", r, [201, 429, 503, "network"]);
      if (r.status === 201) accepted.push(ep.episodeHash);
      else await sleep(50);
    }
  };
  const replayer = async () => {
    while (running()) {
      await sleep(200);
      const h = accepted[Math.floor(Math.random() * accepted.length)];
      expect("read attestation", await send(base, "GET", `/v1/attestations/${h}`), [200, "network"]);
    }
  };
  let seenCheckpoint = false;
  const reader = async () => {
    const paths = ["/healthz", "/metrics", "/v1/log/entries?start=0&count=50", "/v1/log/checkpoint", "/v1/validator",
                   `/v1/eligibility/${contributor.address}`];
    for (let i = 0; running(); i++) {
      const p = paths[i % paths.length];
      const r = await send(base, "GET", p, { key: p.startsWith("/v1/elig") ? gw.keys.indexer : undefined });
      // the checkpoint is 404 only until the timer has signed the first one
      const cp = p === "/v1/log/checkpoint";
      if (cp && r.status === 200) seenCheckpoint = true;
      expect(`read ${p.split("?")[0].replace(/0x[0-9a-fA-F]{40}/, "ADDRESS")}`, r, cp && !seenCheckpoint ? [200, 404, "network"] : [200, 429, "network"]);
      await sleep(20);
    }
  };
  const badClient = async () => {
    const huge = "x".repeat(LIMITS.maxBody + 10);
    const cases = [
      () => send(base, "POST", "/v1/episodes", { body: "{\"robot\":", key: ingestKeys[0] }),
      () => send(base, "POST", "/v1/episodes", { body: "{}", key: "han_not_a_key_000000000000" }),
      // the server answers 413 and closes while the client may still be sending: a reset is fine here
      () => send(base, "POST", "/v1/episodes", { body: huge, key: ingestKeys[1] }).then((r) => (r.status === "network" ? { status: 413 } : r)),
      () => send(base, "POST", "/v1/episodes", { body: { robot: "atlas" }, key: ingestKeys[0] }),
      () => send(base, "GET", "/v1/log/proof/inclusion?index=999999999"),
      () => send(base, "PUT", "/v1/episodes"),
    ];
    for (let i = 0; running(); i++) {
      expect("bad input", await cases[i % cases.length](), [400, 401, 404, 405, 413, 429, 503, "network"]);
      await sleep(30);
    }
  };
  // Connection churn: connections that close at once, and slow clients that send half a header and wait.
  const churner = async () => {
    for (let i = 0; running(); i++) {
      await new Promise((resolve) => {
        const s = net.connect(Number(new URL(base).port), "127.0.0.1");
        s.on("error", resolve);
        s.on("close", resolve);
        s.on("connect", () => {
          if (i % 2) s.end();
          else s.write("GET /healthz HTTP/1.1\r\nHost: x\r\n");  // never finished: the read deadline drops it
        });
        setTimeout(() => s.destroy(), LIMITS.readTimeoutMs * 2);
      });
      count("churn", i % 2 ? "closed" : "slow");
    }
  };
  let peakKb = 0, maxFds = 0, boundKb = Infinity;
  const sampler = async () => {
    const t0 = Date.now();
    while (running()) {
      await sleep(10000);
      const rss = status("VmRSS"), n = fds();
      peakKb = Math.max(peakKb, rss);
      maxFds = Math.max(maxFds, n);
      console.log(`soak: t=${Math.round((Date.now() - t0) / 1000)} s rss ${(rss / 1024).toFixed(0)} MiB fds ${n} accepted ${accepted.length}`);
      check(rss <= boundKb, `resident memory ${(rss / 1024).toFixed(0)} MiB within the bound`);
    }
  };
  const traffic = () => Promise.all([...[...Array(12).keys()].map(submitter), replayer(), reader(), reader(), badClient(),
                                     churner(), churner(), sampler()]);
  // Warm-up: 15 s of the whole mix (every lazily opened database connection and pool slot exists after
  // it), a quiet pause, then the idle baseline and the bound; then the soak itself.
  stopAt = Date.now() + 15000;
  await traffic();
  await sleep(LIMITS.readTimeoutMs * 2 + 1000);
  const rssWarmKb = status("VmRSS"), fdIdle = fds(), idleTargets = fdTargets();
  // Each admitted job holds at most one body and one motion; a connection being read at most one body.
  boundKb = rssWarmKb + ((LIMITS.workers + LIMITS.queue) * 4 * LIMITS.maxBody + 64 * LIMITS.maxBody) / 1024 + 128 * 1024;
  console.log(`soak: ${durationS} s; workers ${LIMITS.workers}, queue ${LIMITS.queue}, per key ${LIMITS.perKey}, max body ${LIMITS.maxBody} B`);
  console.log(`soak: resident after warm-up ${(rssWarmKb / 1024).toFixed(0)} MiB; bound ${(boundKb / 1024).toFixed(0)} MiB; idle descriptors ${fdIdle}`);
  stopAt = Date.now() + durationS * 1000;
  await traffic();

  // Quiet again: descriptors back to idle once the slow clients' deadline and the clients' keep-alive
  // have passed (a leaked descriptor never comes back; give it 20 s).
  let fdAfter = fds(), quietMs = 0;
  for (; fdAfter > fdIdle + 2 && quietMs < 20000; quietMs += 1000) {
    await sleep(1000);
    fdAfter = fds();
  }
  const hwmKb = status("VmHWM");
  console.log(`soak: after the traffic: descriptors ${fdAfter} after ${quietMs / 1000} s quiet (idle ${fdIdle}, most ${maxFds}); peak resident ${(hwmKb / 1024).toFixed(0)} MiB (bound ${(boundKb / 1024).toFixed(0)} MiB)`);
  const grown = fdTargets().filter((t) => !idleTargets.includes(t));
  check(fdAfter <= fdIdle + 2, `no descriptor leak (${fdAfter} open after, ${fdIdle} idle; new: ${grown.join(" ")})`);
  check(hwmKb <= boundKb, `peak resident memory ${(hwmKb / 1024).toFixed(0)} MiB within the bound ${(boundKb / 1024).toFixed(0)} MiB`);

  // Every 201 is in the log under a signed checkpoint.
  const made = await call(base, "POST", "/v1/log/checkpoint", { key: gw.keys.admin });
  check([200, 201].includes(made.status), `final checkpoint (${made.status})`);
  const cp = (await call(base, "GET", "/v1/log/checkpoint")).body;
  let proven = 0;
  for (const h of accepted) {
    const a = await call(base, "GET", `/v1/attestations/${h}`);
    const p = a.body?.inclusionProof;
    if (a.status === 200 && p && rootFromInclusion(p.leaf_index, p.tree_size, p.leaf_hash, p.proof) === cp.rootHash) proven++;
    else check(false, `accepted ${h} is in the log under the checkpoint`);
  }
  check(cp.treeSize === accepted.length, `the log holds exactly the accepted episodes (${cp.treeSize} vs ${accepted.length})`);
  console.log(`soak: ${accepted.length} episodes answered 201, ${proven} proven against the checkpoint (tree size ${cp.treeSize})`);
  console.log(`soak: answers ${JSON.stringify(Object.fromEntries([...tally].sort()))}`);
  for (const b of bad) check(false, `unexpected answer: ${b}`);
} finally {
  const stopped = await gw.stop({ keep: true });
  check(stopped.code === 0, `serve exits 0 on SIGTERM (${JSON.stringify(stopped)})`);
}
// No chain in the soak: the oracle set is the gateway's one key, quorum 1.
const audit = spawnSync(hanctl, ["audit", "--db", gw.db, "--oracles", gw.oracle, "--quorum", "1"]);
console.log(`soak: hanctl audit --db --oracles ORACLE --quorum 1: exit ${audit.status}: ${audit.stdout.toString().trim()} ${audit.stderr.toString().trim().slice(-300)}`);
check(audit.status === 0, "hanctl audit --db passes");
fs.rmSync(gw.dataDir, { recursive: true, force: true });
finish("soak");
