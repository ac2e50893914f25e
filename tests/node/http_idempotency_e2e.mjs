// Idempotency under concurrency (SPEC §2 step 4, §3.3): the same signed episode 20 times from 8 clients
// at once → one 201, the rest 200 with the same body; one attestation, one leaf, one eligibility record,
// and one signature ever made (the signer's own count, read from /metrics). One gate run, on a 2 s walk.
//   node tests/node/http_idempotency_e2e.mjs HANCTL
import fs from "node:fs";
import http from "node:http";
import { Wallet } from "ethers";
import { call, gatewayDomain, signDeviceBinding, signEpisode } from "../../examples/han_client.mjs";
import { WALK_CSV, check, csvFrames, finish, metricValue, rowCounts, startGateway } from "./gateway_fixture.mjs";

const hanctl = process.argv[2];
// No timer checkpoint during the test (it would be a second signature); queues large enough for 20.
const gw = await startGateway(hanctl, {
  env: { HAN_SERVER_CHECKPOINT_INTERVAL_S: "86400", HAN_SERVER_QUEUE_PER_KEY: "32", HAN_SERVER_QUEUE_CAPACITY: "32" },
  roles: ["ingest", "auditor"],
});
const { base } = gw;

try {
  const domain = await gatewayDomain(base);
  const contributor = Wallet.createRandom(), device = Wallet.createRandom();
  const now = Math.floor(Date.now() / 1000);
  await call(base, "POST", "/v1/devices", { body: await signDeviceBinding(domain, contributor, device.address, now), key: gw.keys.ingest });
  const episode = JSON.stringify(await signEpisode(domain, device, {
    contributor: contributor.address, task: "walk_forward", csv: csvFrames(fs.readFileSync(WALK_CSV, "utf8"), 60), fps: 30,
    capturedAt: now, scores: { V1: 0.9, V2: 0.8, V3: 0.7 }, diversity: 0.5,
  }));
  const before = rowCounts(gw.db);

  // 8 clients, each its own connection pool, 20 submissions between them, all in flight together.
  const clients = Array.from({ length: 8 }, () => new http.Agent({ keepAlive: true, maxSockets: 1 }));
  const post = (agent) => new Promise((resolve, reject) => {
    const req = http.request(base + "/v1/episodes", {
      method: "POST", agent, headers: { "content-type": "application/json", authorization: `Bearer ${gw.keys.ingest}` },
    }, (res) => {
      let text = "";
      res.on("data", (d) => (text += d));
      res.on("end", () => resolve({ status: res.statusCode, body: JSON.parse(text) }));
    });
    req.on("error", reject);
    req.end(episode);
  });
  const answers = await Promise.all(Array.from({ length: 20 }, (_, i) => post(clients[i % 8])));
  clients.forEach((c) => c.destroy());
  const statuses = answers.map((a) => a.status);
  check(statuses.filter((s) => s === 201).length === 1, `exactly one 201 (got ${statuses.join(",")})`);
  check(statuses.every((s) => s === 201 || s === 200), `every other answer is 200 (got ${statuses.join(",")})`);
  const first = answers.find((a) => a.status === 201)?.body ?? answers[0].body;
  check(answers.every((a) => a.body.digest === first.digest && JSON.stringify(a.body.signatures) === JSON.stringify(first.signatures) &&
                             a.body.logIndex === first.logIndex), "every answer carries the same attestation and signature");

  const after = rowCounts(gw.db);
  const grew = Object.fromEntries(Object.keys(after).map((t) => [t, after[t] - (before[t] ?? 0)]).filter(([, d]) => d !== 0));
  console.log(`rows added: ${JSON.stringify(grew)}`);
  check(grew.log_leaves === 1, "one log leaf");
  check(grew.attestations === 1, "one attestation");
  check(grew.eligibility === 1, "one eligibility record");
  const entries = (await call(base, "GET", "/v1/log/entries")).body;
  check(entries.treeSize === 1, `the log has one leaf (treeSize ${entries.treeSize})`);
  const el = await call(base, "GET", `/v1/eligibility/${contributor.address}`, { key: gw.keys.auditor });
  check(el.status === 200 && el.body.records.length === 1, `one eligibility record served (${el.text.slice(0, 200)})`);
  const metrics = (await call(base, "GET", "/metrics")).text;
  check(metricValue(metrics, "han_oracle_signatures_made") === 1, `one signature ever made (metrics: ${metricValue(metrics, "han_oracle_signatures_made")})`);
} finally {
  await gw.stop();
}
finish("http_idempotency_e2e");
