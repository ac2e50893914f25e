// Overload (SPEC §9 capacity controls): far more distinct episodes than one worker and a queue of two
// can hold, from two API keys at once. The excess is answered 429 (a key over its share) or 503 (the
// queue full) with Retry-After, at once; the server's resident memory stays bounded; every episode
// answered 201 is in the log afterwards, with a proof against a signed checkpoint.
//   node tests/node/http_overload_e2e.mjs HANCTL
import fs from "node:fs";
import { Wallet } from "ethers";
import { call, gatewayDomain, signDeviceBinding, signEpisode } from "../../examples/han_client.mjs";
import { WALK_CSV, check, csvFrames, finish, rootFromInclusion, startGateway } from "./gateway_fixture.mjs";

const hanctl = process.argv[2];
const gw = await startGateway(hanctl, {
  env: { HAN_SERVER_VALIDATOR_WORKERS: "1", HAN_SERVER_QUEUE_CAPACITY: "2", HAN_SERVER_QUEUE_PER_KEY: "2" },
  roles: ["ingest", "ingest", "admin"],
});
const { base } = gw;
const memKb = (field) => Number(fs.readFileSync(`/proc/${gw.pid}/status`, "utf8").match(new RegExp(`${field}:\\s+(\\d+)`))[1]);

try {
  const domain = await gatewayDomain(base);
  const contributor = Wallet.createRandom(), device = Wallet.createRandom();
  const now = Math.floor(Date.now() / 1000);
  await call(base, "POST", "/v1/devices", { body: await signDeviceBinding(domain, contributor, device.address, now), key: gw.keys.ingest });
  // 24 distinct 1.5 s motions: the same walk, its first root x moved by i nanometres.
  const base45 = csvFrames(fs.readFileSync(WALK_CSV, "utf8"), 45).split("\n");
  const bodies = [];
  for (let i = 0; i < 24; i++) {
    const rows = [...base45];
    const first = rows[0].split(",");
    first[0] = String(Number(first[0]) + i * 1e-9);
    rows[0] = first.join(",");
    bodies.push(await signEpisode(domain, device, { contributor: contributor.address, task: "walk_forward", csv: rows.join("\n"),
      fps: 30, capturedAt: now, scores: { V1: 0.9, V2: 0.8, V3: 0.7 }, diversity: 0.5 }));
  }
  const rssStart = memKb("VmRSS");
  const [keyA, keyB] = gw.keyList.filter((k) => k.role === "ingest").map((k) => k.key);
  const answers = await Promise.all(bodies.map((b, i) => call(base, "POST", "/v1/episodes", { body: b, key: i % 2 ? keyA : keyB })));
  const statuses = answers.map((a) => a.status);
  console.log(`statuses: ${statuses.join(",")}`);
  const refused = answers.filter((a) => a.status === 429 || a.status === 503);
  check(refused.length > 0, "the load beyond capacity is refused");
  check(refused.every((a) => Number(a.headers.get("retry-after")) >= 1), "every refusal carries Retry-After");
  check(refused.every((a) => ["client_queue_full", "queue_full", "rate_limited"].includes(a.body?.error)), "refusals name their reason");
  check(statuses.every((s) => [201, 429, 503].includes(s)), "every answer is 201, 429 or 503");
  const accepted = bodies.filter((_, i) => statuses[i] === 201);
  check(accepted.length >= 1 && accepted.length <= 6, `at most workers + queue per key pair were admitted (${accepted.length})`);

  const hwmMb = memKb("VmHWM") / 1024;
  console.log(`resident: start ${(rssStart / 1024).toFixed(0)} MiB, peak ${hwmMb.toFixed(0)} MiB`);
  check(hwmMb < 1024, `peak resident memory stays bounded (${hwmMb.toFixed(0)} MiB < 1 GiB)`);

  // Every 201 is in the log, under a signed checkpoint.
  await call(base, "POST", "/v1/log/checkpoint", { key: gw.keys.admin });
  const cp = (await call(base, "GET", "/v1/log/checkpoint")).body;
  check(cp.treeSize === accepted.length, `the log holds exactly the accepted episodes (${cp.treeSize} vs ${accepted.length})`);
  for (const b of accepted) {
    const a = await call(base, "GET", `/v1/attestations/${b.episodeHash}`);
    const p = a.body?.inclusionProof;
    check(a.status === 200 && p && rootFromInclusion(p.leaf_index, p.tree_size, p.leaf_hash, p.proof) === cp.rootHash,
          `accepted ${b.episodeHash} is in the log under the checkpoint`);
  }
  for (const b of bodies.filter((_, i) => statuses[i] !== 201)) {
    const a = await call(base, "GET", `/v1/attestations/${b.episodeHash}`);
    check(a.status === 404, "a refused episode left nothing");
  }
} finally {
  await gw.stop();
}
finish("http_overload_e2e");
