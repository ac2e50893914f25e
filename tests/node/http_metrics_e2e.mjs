// GET /metrics (SPEC §9: request counts and latencies, episodes by band, MPJPE and foot-skate histograms,
// validator seconds) after one accepted and one rejected episode and two dry runs: every family the
// gateway exports is there with its type and a value that follows from the requests sent; the MPJPE and
// foot-skate histograms hold the gate's numbers of both episodes (the 201's and the 422's `metrics`).
// The CSV motions go without `fps` where SPEC §4.1 allows it (30 fps unless told), on both endpoints.
//   node tests/node/http_metrics_e2e.mjs HANCTL
import fs from "node:fs";
import { Wallet } from "ethers";
import { call, episodeHashFromCsv, gatewayDomain, signDeviceBinding, signEpisode } from "../../examples/han_client.mjs";
import { WALK_CSV, check, csvFrames, finish, startGateway } from "./gateway_fixture.mjs";

const hanctl = process.argv[2];
// No timer checkpoint during the test: the signature count and the log size are the episodes' alone.
const gw = await startGateway(hanctl, { env: { HAN_SERVER_CHECKPOINT_INTERVAL_S: "86400" } });
const { base } = gw;
const ingest = gw.keys.ingest;

// Prometheus text → {name: [{labels, value}]} and {name: type}.
function parseMetrics(text) {
  const samples = {}, types = {}, help = {};
  for (const line of text.split("\n")) {
    let m;
    if ((m = line.match(/^# TYPE (\S+) (\S+)$/))) types[m[1]] = m[2];
    else if ((m = line.match(/^# HELP (\S+) (.*)$/))) help[m[1]] = m[2];
    else if ((m = line.match(/^([a-zA-Z_:][a-zA-Z0-9_:]*)(?:\{(.*)\})? (\S+)$/))) {
      const labels = Object.fromEntries([...(m[2] ?? "").matchAll(/(\w+)="((?:[^"\\]|\\.)*)"/g)].map((x) => [x[1], x[2]]));
      (samples[m[1]] ??= []).push({ labels, value: Number(m[3]) });
    }
  }
  return { samples, types, help };
}
const matching = (labels, want) => Object.entries(want).every(([k, v]) => labels[k] === v);

try {
  const domain = await gatewayDomain(base);
  const contributor = Wallet.createRandom(), device = Wallet.createRandom();
  const now = Math.floor(Date.now() / 1000);
  const bound = await call(base, "POST", "/v1/devices", { body: await signDeviceBinding(domain, contributor, device.address, now), key: ingest });
  check(bound.status === 201, `setup: bind a device (${bound.status} ${bound.text})`);
  const walk = fs.readFileSync(WALK_CSV, "utf8");
  const fields = { contributor: contributor.address, task: "walk_forward", fps: 30, capturedAt: now,
                   scores: { V1: 0.9, V2: 0.8, V3: 0.7 }, diversity: 0.5 };
  let pooled = 0;  // requests run on the validator pool: each one is a han_validator_seconds observation
  const post = (p, body) => { pooled++; return call(base, "POST", p, { body, key: ingest }); };

  // Accepted: a 2 s walk, its hash made at 30 fps, sent without fps.
  const two = csvFrames(walk, 60);
  const { fps, ...accepted } = await signEpisode(domain, device, { ...fields, csv: two });
  const acc = await post("/v1/episodes", accepted);
  check(acc.status === 201, `a CSV episode without fps → 201 (got ${acc.status} ${acc.text.slice(0, 300)})`);
  check(acc.body?.typedData?.message?.episodeHash === episodeHashFromCsv(two, 30),
        "its episodeHash is the §4.1 hash at 30 fps");
  // Rejected: 0.7 s is below the gate's shortest episode (band 0, 422 with the gate's metrics).
  const short = csvFrames(walk, 21);
  const rej = await post("/v1/episodes", await signEpisode(domain, device, { ...fields, csv: short }));
  check(rej.status === 422 && rej.body?.error === "rejected" && typeof rej.body?.metrics === "object",
        `a too-short episode → 422 rejected with metrics (got ${rej.status} ${rej.text.slice(0, 300)})`);

  // Dry runs: without fps the motion is read at 30 fps; a given fps is used as given, and still checked.
  const dry = await post("/v1/validate", { motionCsv: short });
  check(dry.status === 200 && dry.body.episodeHash === episodeHashFromCsv(short, 30),
        `POST /v1/validate without fps → 200, hashed at 30 fps (got ${dry.status} ${dry.text.slice(0, 300)})`);
  const dry60 = await post("/v1/validate", { motionCsv: short, fps: 60 });
  check(dry60.status === 200 && dry60.body.episodeHash === episodeHashFromCsv(short, 60),
        `POST /v1/validate with fps 60 → hashed at 60 fps (got ${dry60.status})`);
  const badFps = await post("/v1/validate", { motionCsv: short, fps: "30" });
  check(badFps.status === 400 && badFps.body.error === "invalid_field" && badFps.body.field === "fps",
        `a given fps that is not a number is still refused (got ${badFps.status} ${badFps.text})`);

  const text = (await call(base, "GET", "/metrics")).text;
  const { samples, types, help } = parseMetrics(text);
  const value = (name, want = {}) => {
    const found = (samples[name] ?? []).filter((s) => matching(s.labels, want));
    return found.length === 1 ? found[0].value : undefined;
  };
  const families = {
    han_http_requests_total: "counter", han_http_request_duration_seconds: "histogram",
    han_episodes_total: "counter", han_overload_refusals_total: "counter",
    han_episode_mpjpe_mm: "histogram", han_episode_foot_skate_cm_s: "histogram", han_validator_seconds: "histogram",
    han_validation_queue_depth: "gauge", han_validation_running: "gauge", han_log_size: "gauge",
    han_oracle_signatures_made: "gauge",
  };
  // A labelled family is written once it has a series: nothing was refused, so no refusal counter yet.
  const untilCounted = new Set(["han_overload_refusals_total"]);
  for (const [name, type] of Object.entries(families)) {
    if (untilCounted.has(name) && !(name in types)) continue;
    check(types[name] === type, `${name} is exported as a ${type} (got ${types[name]})`);
    check(typeof help[name] === "string" && help[name].length > 0, `${name} has a HELP line`);
  }
  for (const name of Object.keys(types)) check(name in families, `${name} is exported but not checked here (add it)`);

  // Request counts and latencies.
  check(value("han_http_requests_total", { route: "/v1/episodes", method: "POST", status: "201" }) === 1, "one POST /v1/episodes 201 counted");
  check(value("han_http_requests_total", { route: "/v1/episodes", method: "POST", status: "422" }) === 1, "one POST /v1/episodes 422 counted");
  check(value("han_http_requests_total", { route: "/v1/validate", method: "POST", status: "200" }) === 2, "two dry runs counted");
  check(value("han_http_requests_total", { route: "/v1/validate", method: "POST", status: "400" }) === 1, "the refused dry run counted");
  const episodesLatency = value("han_http_request_duration_seconds_count", { route: "/v1/episodes" });
  check(episodesLatency === 2, `the latency of both submissions observed (got ${episodesLatency})`);
  const latencySum = value("han_http_request_duration_seconds_sum", { route: "/v1/episodes" });
  check(latencySum > 0 && latencySum < 600, `their latency sum is a time (got ${latencySum} s)`);
  check(value("han_http_request_duration_seconds_bucket", { route: "/v1/episodes", le: "+Inf" }) === 2, "the +Inf bucket holds both");

  // Episodes by band.
  check(value("han_episodes_total", { band: String(acc.body?.band), status: "201" }) === 1, `the accepted episode counted in its band ${acc.body?.band}`);
  check(value("han_episodes_total", { band: "0", status: "422" }) === 1, "the rejected episode counted in band 0");

  // The histograms: each holds both episodes' numbers, exactly as answered (scaled back from the
  // attestation's integers: micrometres → mm, µm/s → cm/s).
  const histogram = (name, key, scale) => {
    const want = [acc.body?.metrics?.[key], rej.body?.metrics?.[key]].map((v) => v / scale);
    const count = value(`${name}_count`), sum = value(`${name}_sum`);
    check(count === 2, `${name} counts the accepted and the rejected episode (count ${count})`);
    const expected = want[0] + want[1];
    check(Number.isFinite(sum) && Math.abs(sum - expected) <= 1e-6 * Math.max(1, expected),
          `${name}_sum ${sum} = the answers' ${key} / ${scale} (${want.join(" + ")})`);
    const buckets = (samples[`${name}_bucket`] ?? []).map((s) => s.value);
    check(buckets.length > 1 && buckets.every((v, i) => i === 0 || v >= buckets[i - 1]) && buckets.at(-1) === 2,
          `${name} buckets are cumulative up to +Inf = 2 (${buckets.join(",")})`);
    check(/\b422\b/.test(help[name] ?? "") && /\b201\b/.test(help[name] ?? ""), `${name}'s HELP says it holds 201 and 422 answers: ${help[name]}`);
  };
  histogram("han_episode_mpjpe_mm", "mpjpeMicrometers", 1000);
  histogram("han_episode_foot_skate_cm_s", "footSkateMicrometersPerSecond", 10000);

  // Validator seconds: one observation per pooled request (both episodes, every dry run, the refused one too).
  const vCount = value("han_validator_seconds_count"), vSum = value("han_validator_seconds_sum");
  check(vCount === pooled, `han_validator_seconds counts the ${pooled} pooled requests (got ${vCount})`);
  check(vSum > 0 && vSum <= latencySum + (value("han_http_request_duration_seconds_sum", { route: "/v1/validate" }) ?? 0) + 1e-3,
        `han_validator_seconds_sum ${vSum} is within the pooled requests' latency`);

  // Gauges read at scrape time; nothing refused.
  // A worker counts itself done just after it hands over the answer, so the client can scrape first: the
  // gauges are read until they settle (at most 2 s).
  let idle = false;
  for (let i = 0; i < 40 && !idle; i++) {
    const g = parseMetrics((await call(base, "GET", "/metrics")).text).samples;
    idle = g.han_validation_queue_depth?.[0]?.value === 0 && g.han_validation_running?.[0]?.value === 0;
    if (!idle) await new Promise((r) => setTimeout(r, 50));
  }
  check(idle, "no validation job left");
  check(value("han_log_size") === 1, `one leaf in the log (got ${value("han_log_size")})`);
  check(value("han_oracle_signatures_made") === 1, `one signature made (got ${value("han_oracle_signatures_made")})`);
  check((samples.han_overload_refusals_total ?? []).length === 0, "no overload refusal counted");
} finally {
  await gw.stop();
}
finish("http_metrics_e2e");
