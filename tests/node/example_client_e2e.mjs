// The README's example client as a user runs it: examples/submit_episode.mjs against a real `hanctl serve`.
// Twice with --fresh-copy 1 (as scripts/run.sh does each run): two new episodes, each 201 and verified with
// ethers; without it the same walk again is the same episode (200). A 60-fps G1 Moves clip (the reference
// set) with --fps 60 is accepted and its episodeHash is hanctl hash-motion's.
//   node tests/node/example_client_e2e.mjs HANCTL
import { execFileSync, spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { ROOT, check, finish, startGateway } from "./gateway_fixture.mjs";

const hanctl = process.argv[2];
const gw = await startGateway(hanctl, { roles: ["ingest"] });
const client = path.join(ROOT, "examples/submit_episode.mjs");
const submit = (...extra) => {
  const r = spawnSync(process.execPath, [client, "--url", gw.base, "--key", gw.keys.ingest, ...extra], { encoding: "utf8" });
  const out = r.status === 0 ? JSON.parse(r.stdout) : null;
  return { code: r.status, out, status: (r.stderr.match(/POST \/v1\/episodes → (\d+)/) ?? [])[1], err: r.stderr };
};
try {
  const a = submit("--fresh-copy", "1"), b = submit("--fresh-copy", "1");
  for (const [name, r] of [["first", a], ["second", b]]) {
    check(r.code === 0 && r.status === "201", `${name} --fresh-copy run: 201 (${r.code} ${r.status} ${r.err.slice(0, 400)})`);
    check(r.out && r.out.signer === gw.oracle, `${name}: ethers recovers the oracle (${r.out?.signer})`);
  }
  check(a.out && b.out && a.out.episodeHash !== b.out.episodeHash, "two fresh copies are two episodes");
  const plain1 = submit(), plain2 = submit();
  check(plain1.status === "201" && plain2.status === "200", `the same walk twice: 201 then 200 (${plain1.status}, ${plain2.status})`);

  const clip = path.join(ROOT, "../shared/reference/motions/g1_moves/M_ShortMove15.csv");
  check(fs.existsSync(clip), `the reference clip is there (${clip})`);
  const moves = submit("--motion", clip, "--fps", "60", "--task", "dance");
  check(moves.code === 0 && moves.status === "201", `a 60-fps G1 Moves clip: 201 (${moves.status} ${moves.err.slice(0, 400)})`);
  const hash = execFileSync(hanctl, ["hash-motion", clip, "--fps", "60"]).toString().trim();
  check(moves.out && moves.out.episodeHash === hash, `its episodeHash is hanctl hash-motion's (${moves.out?.episodeHash} ${hash})`);
} finally {
  await gw.stop();
}
finish("example_client_e2e");
