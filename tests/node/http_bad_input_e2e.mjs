// The bad-input table (SPEC §2 step 1–3, §9): every case is answered with its 4xx and a JSON
// {error, detail, field} naming the field, and leaves the database exactly as it was (every table's row
// count and the log root). No case reaches the physics gate.
//   node tests/node/http_bad_input_e2e.mjs HANCTL
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import { Wallet } from "ethers";
import { call, gatewayDomain, signDeviceBinding, signEpisode } from "../../examples/han_client.mjs";
import { WALK_CSV, check, csvFrames, finish, rowCounts, startGateway } from "./gateway_fixture.mjs";

const hanctl = process.argv[2];
// Small limits so that "too long" and "too large" are cheap to send.
const gw = await startGateway(hanctl, {
  env: { HAN_EPISODES_MAX_DURATION_S: "5", HAN_SERVER_MAX_BODY_BYTES: "600000" },
  roles: ["ingest", "indexer", "admin"],
});
const { base } = gw;
const K = gw.keys;

try {
  const domain = await gatewayDomain(base);
  const contributor = Wallet.createRandom(), device = Wallet.createRandom();
  const other = Wallet.createRandom(), otherDevice = Wallet.createRandom(), stranger = Wallet.createRandom();
  const now = Math.floor(Date.now() / 1000);
  for (const [c, d] of [[contributor, device], [other, otherDevice]]) {
    const r = await call(base, "POST", "/v1/devices", { body: await signDeviceBinding(domain, c, d.address, now), key: K.ingest });
    check(r.status === 201, `setup: bind a device (${r.status} ${r.text})`);
  }
  const walk = fs.readFileSync(WALK_CSV, "utf8");
  const short = csvFrames(walk, 60);  // 2 s
  const fields = { contributor: contributor.address, task: "walk_forward", csv: short, fps: 30, capturedAt: now,
                   scores: { V1: 0.9, V2: 0.8, V3: 0.7 }, diversity: 0.5 };
  const good = await signEpisode(domain, device, fields);
  const signedBy = (dev, over) => signEpisode(domain, dev, { ...fields, ...over });
  const mut = (f) => { const b = structuredClone(good); f(b); return b; };
  const rows = short.trim().split("\n");
  const csvWith = (row, col, v) => { const r = rows.map((l) => l.split(",")); r[row][col] = v; return r.map((x) => x.join(",")).join("\n") + "\n"; };

  const before = rowCounts(gw.db);
  const rootAtStart = JSON.parse(execFileSync(hanctl, ["log", "root", "--db", gw.db]).toString());
  const rootBefore = (await call(base, "GET", "/v1/log/entries?count=1000")).body;
  const logRoot = () => JSON.parse(execFileSync(hanctl, ["log", "root", "--db", gw.db]).toString());

  const P = (body, key = K.ingest, path = "/v1/episodes") => ({ method: "POST", path, body, key });
  // [name, request, status, error code (null: any), field (string, or RegExp)]
  const cases = [
    ["no API key", P(good, null), 401, "unauthorized", "Authorization"],
    ["unknown API key", P(good, "han_not_a_real_key_0000000000"), 401, "unauthorized", "Authorization"],
    ["wrong role (indexer submits)", P(good, K.indexer), 403, "forbidden", "Authorization"],
    ["claim attempt", P({ contributor: contributor.address }, K.ingest, "/v1/claims"), 403, "claims_disabled", ""],
    ["claim attempt as admin", P({}, K.admin, "/v1/claims"), 403, "claims_disabled", ""],
    ["oversized body", P(JSON.stringify({ ...good, motionCsv: walk.repeat(6) })), 413, "body_too_large", "body"],
    ["malformed JSON", P("{\"robot\": \"unitree_g1\","), 400, "invalid_json", "body"],
    ["JSON array body", P("[1,2,3]"), 400, "invalid_json", "body"],
    ["empty body", P(""), 400, "invalid_json", "body"],
    ["NaN literal in JSON", P(JSON.stringify(good).replace("\"diversity\":0.5", "\"diversity\":NaN")), 400, "invalid_json", "body"],
    // 500 KB nested 250 000 deep killed the server (a recursive copy or dump overflowed the stack): every
    // later case answering is part of the check.
    ["physics nested 250 000 deep", P(JSON.stringify(good).replace(/}$/, ",\"physics\":{\"a\":" + "[".repeat(250000) + "]".repeat(250000) + "}}")),
     400, "json_too_deep", "body"],
    ["motion nested 250 000 deep (validate)", P("{\"motion\":{\"a\":" + "[".repeat(250000) + "]".repeat(250000) + "}}", K.ingest, "/v1/validate"),
     400, "json_too_deep", "body"],
    ["a key given twice", P(JSON.stringify(good).replace(/}$/, ",\"task\":\"dance\"}")), 400, "json_duplicate_key", "task"],
    ["missing robot", P(mut((b) => delete b.robot)), 400, "missing_field", "robot"],
    ["robot is a number", P(mut((b) => (b.robot = 29))), 400, "invalid_field", "robot"],
    ["wrong robot", P(mut((b) => (b.robot = "atlas"))), 400, "unknown_robot", "robot"],
    ["missing task", P(mut((b) => delete b.task)), 400, "missing_field", "task"],
    ["empty task", P(mut((b) => (b.task = ""))), 400, "invalid_field", "task"],
    ["missing contributor", P(mut((b) => delete b.contributor)), 400, "missing_field", "contributor"],
    ["contributor not an address", P(mut((b) => (b.contributor = "0x1234"))), 400, "invalid_field", "contributor"],
    ["zero contributor", P(mut((b) => (b.contributor = "0x" + "00".repeat(20)))), 400, "invalid_field", "contributor"],
    ["missing capturedAt", P(mut((b) => delete b.capturedAt)), 400, "missing_field", "capturedAt"],
    ["negative capturedAt", P(mut((b) => (b.capturedAt = -5))), 400, "invalid_field", "capturedAt"],
    ["capturedAt as a string", P(mut((b) => (b.capturedAt = "yesterday"))), 400, "invalid_field", "capturedAt"],
    ["future capturedAt (signed)", P(await signedBy(device, { capturedAt: now + 3600 })), 403, "captured_in_future", "capturedAt"],
    ["capturedAt too old (signed)", P(await signedBy(device, { capturedAt: now - 30 * 86400 })), 403, "capture_too_old", "capturedAt"],
    ["missing submissionSignature", P(mut((b) => delete b.submissionSignature)), 400, "missing_field", "submissionSignature"],
    ["submissionSignature not hex", P(mut((b) => (b.submissionSignature = "0xzz"))), 400, "invalid_field", "submissionSignature"],
    ["bad device signature (v = 29)", P(mut((b) => (b.submissionSignature = b.submissionSignature.slice(0, -2) + "1d"))), 401, "invalid_submission_signature", "submissionSignature"],
    ["signed by an unbound device", P(await signedBy(stranger)), 403, "device_not_bound", "submissionSignature"],
    ["signed for another task", P(mut((b) => (b.task = "dance"))), 403, null, "submissionSignature"],
    ["device bound to another contributor", P(await signedBy(otherDevice)), 403, "device_contributor_mismatch", "contributor"],
    ["missing scores", P(mut((b) => delete b.scores)), 400, "missing_field", "scores"],
    ["scores not an object", P(mut((b) => (b.scores = [0.9]))), 400, "invalid_field", "scores"],
    ["score above 1", P(mut((b) => (b.scores.V1 = 1.5))), 400, "invalid_field", "scores.V1"],
    ["score as a string", P(mut((b) => (b.scores.V2 = "high"))), 400, "invalid_field", "scores.V2"],
    ["unknown score", P(mut((b) => (b.scores.V9 = 0.5))), 400, "unknown_field", "scores.V9"],
    ["a score missing", P(mut((b) => delete b.scores.V3)), 400, "missing_field", "scores.V3"],
    ["missing diversity", P(mut((b) => delete b.diversity)), 400, "missing_field", "diversity"],
    ["diversity negative", P(mut((b) => (b.diversity = -0.1))), 400, "invalid_field", "diversity"],
    ["embedding a string", P(mut((b) => (b.embedding = "0.1,0.2"))), 400, "invalid_field", "embedding"],
    ["embedding with a string", P(mut((b) => (b.embedding = [0.1, "x"]))), 400, "invalid_field", "embedding[1]"],
    ["embedding too long", P(mut((b) => (b.embedding = new Array(5000).fill(0.1)))), 400, "invalid_field", "embedding"],
    ["wrong episodeHash", P(mut((b) => (b.episodeHash = "0x" + "ab".repeat(32)))), 400, "episode_hash_mismatch", "episodeHash"],
    ["malformed episodeHash", P(mut((b) => (b.episodeHash = "0x1234"))), 400, "invalid_field", "episodeHash"],
    ["both motion and motionCsv", P(mut((b) => (b.motion = {}))), 400, "invalid_field", "motion"],
    ["no motion at all", P(mut((b) => delete b.motionCsv)), 400, "missing_field", "motion"],
    ["motionCsv not a string", P(mut((b) => (b.motionCsv = 42))), 400, "invalid_field", "motionCsv"],
    ["motion not an object", P(mut((b) => { delete b.motionCsv; delete b.fps; b.motion = "walk"; })), 400, "invalid_field", "motion"],
    // Without fps a CSV is read at 30 (SPEC §4.1): the hash signed at 60 fps is not its hash.
    ["CSV without fps, hashed at 60", P(await signedBy(device, { fps: 60 }).then(({ fps, ...b }) => b)), 400, "episode_hash_mismatch", "episodeHash"],
    ["fps a string", P(mut((b) => (b.fps = "30"))), 400, "invalid_field", "fps"],
    ["fps below 10", P(mut((b) => (b.fps = 5))), 400, null, "fps"],
    ["fps above 240", P(mut((b) => (b.fps = 1000))), 400, null, "fps"],
    ["NaN in the motion", P(mut((b) => (b.motionCsv = csvWith(3, 9, "nan")))), 400, null, /^motionCsv/],
    ["non-number in the motion", P(mut((b) => (b.motionCsv = csvWith(3, 9, "abc")))), 400, null, /^motionCsv/],
    ["a joint missing (28 joints)", P(mut((b) => (b.motionCsv = rows.map((l) => l.split(",").slice(0, -1).join(",")).join("\n")))), 400, null, /^motionCsv/],
    ["unnormalised quaternion", P(mut((b) => (b.motionCsv = csvWith(2, 6, "2")))), 400, null, /^motionCsv/],
    ["too many frames (10 s > 5 s limit)", P(mut((b) => (b.motionCsv = walk))), 400, null, /^motionCsv/],
    ["unknown field", P(mut((b) => (b.extra = 1))), 400, "unknown_field", "extra"],
    ["physics not an object", P(mut((b) => (b.physics = "fine"))), 400, "invalid_field", "physics"],
    ["validate without a key", P({ motionCsv: short, fps: 30 }, null, "/v1/validate"), 401, "unauthorized", "Authorization"],
    ["checkpoint with an ingest key", P(undefined, K.ingest, "/v1/log/checkpoint"), 403, "forbidden", "Authorization"],
    ["device binding, bad signature", P({ ...(await signDeviceBinding(domain, contributor, Wallet.createRandom().address, now)), signature: "0x" + "11".repeat(65) }, K.ingest, "/v1/devices"), 401, null, "signature"],
    ["device rebound to someone else", P(await signDeviceBinding(domain, stranger, device.address, now), K.ingest, "/v1/devices"), 409, "device_already_bound", "typedData.message.device"],
    ["device binding, unknown field", P({ ...(await signDeviceBinding(domain, contributor, device.address, now)), bogus: 1 }, K.ingest, "/v1/devices"), 400, "unknown_field", "bogus"],
    ["veHAN lock without amount", P({ eventId: "e1", owner: contributor.address, unlockTime: now + 86400 * 30, at: now }, K.indexer, "/v1/vehan/locks"), 400, "missing_field", "amount"],
    ["veHAN lock, unlockTime in the past", P({ eventId: "e2", owner: contributor.address, amount: "1000", unlockTime: now - 60, at: now }, K.indexer, "/v1/vehan/locks"), 400, "unlock_in_past", "unlockTime"],
    ["veHAN lock, unknown field", P({ eventId: "e3", owner: contributor.address, amount: "1000", unlockTime: now + 86400 * 30, at: now, bogus: 1 }, K.indexer, "/v1/vehan/locks"), 400, "unknown_field", "bogus"],
    ["veHAN lock, eventId of 100 000 bytes", P({ eventId: "e".repeat(100000), owner: contributor.address, amount: "1000", unlockTime: now + 86400 * 30, at: now }, K.indexer, "/v1/vehan/locks"), 400, "invalid_field", "eventId"],
    ["credit purchase, amount a number", P({ eventId: "p1", buyer: contributor.address, hanAmount: 5, at: now }, K.indexer, "/v1/credits/purchases"), 400, "invalid_field", "hanAmount"],
    ["credit purchase, zero amount", P({ eventId: "p2", buyer: contributor.address, hanAmount: "0", at: now }, K.indexer, "/v1/credits/purchases"), 400, "zero_amount", "hanAmount"],
    ["credit purchase, misspelt field", P({ eventId: "p3", buyer: contributor.address, hanAmount: "0", at: now, hanamount: "1" }, K.indexer, "/v1/credits/purchases"), 400, "unknown_field", "hanamount"],
    ["credit purchase, eventId of 100 000 bytes", P({ eventId: "p".repeat(100000), buyer: contributor.address, hanAmount: "1000000000000000000", at: now }, K.indexer, "/v1/credits/purchases"), 400, "invalid_field", "eventId"],
    ["validate, unknown field", P({ motionCsv: short, fps: 30, bogus: 1 }, K.ingest, "/v1/validate"), 400, "unknown_field", "bogus"],
    ["validate, an episode field it does not check", P({ motionCsv: short, fps: 30, scores: "x" }, K.ingest, "/v1/validate"), 400, "unknown_field", "scores"],
    ["consistency proof beyond the log", { method: "GET", path: "/v1/log/proof/consistency?from=1&to=99" }, 400, "size_out_of_range", "to"],
    ["attestation, malformed hash", { method: "GET", path: "/v1/attestations/0x1234" }, 400, null, /hash|episodeHash/],
    ["attestation, unknown hash", { method: "GET", path: "/v1/attestations/0x" + "cd".repeat(32) }, 404, null, /.*/],
    ["inclusion proof, index beyond the log", { method: "GET", path: "/v1/log/proof/inclusion?index=5" }, 400, "index_out_of_range", "index"],
    ["unknown endpoint", { method: "GET", path: "/v1/episodes/list" }, 404, "not_found", "path"],
    ["wrong method", { method: "PUT", path: "/v1/episodes" }, 405, "method_not_allowed", "method"],
  ];

  for (const [name, req, status, error, field] of cases) {
    const r = await call(base, req.method, req.path, { body: req.body, key: req.key ?? undefined });
    const b = r.body;
    const fieldOk = b && typeof b.field === "string" && (field instanceof RegExp ? field.test(b.field) : b.field === field);
    const shapeOk = b && typeof b.error === "string" && typeof b.detail === "string";
    check(r.status === status && shapeOk && fieldOk && (error === null || b.error === error),
          `${name}: want ${status} ${error ?? "*"} field=${field}, got ${r.status} ${r.text.slice(0, 300)}`);
  }
  console.log(`${cases.length} bad-input cases sent`);
  check(cases.length >= 40, "at least 40 cases");

  const after = rowCounts(gw.db);
  check(JSON.stringify(after) === JSON.stringify(before), `row counts unchanged:\n before ${JSON.stringify(before)}\n after  ${JSON.stringify(after)}`);
  const rootAfter = (await call(base, "GET", "/v1/log/entries?count=1000")).body;
  check(JSON.stringify(logRoot()) === JSON.stringify(rootAtStart), "the log root is unchanged (hanctl log root)");
  check(JSON.stringify(rootAfter) === JSON.stringify(rootBefore), "the log is unchanged");
  const cp = await call(base, "GET", "/v1/log/checkpoint");
  check(cp.status === 404 || cp.body.treeSize === 0, "no checkpoint covers any leaf");
} finally {
  await gw.stop();
}
finish("http_bad_input_e2e");
