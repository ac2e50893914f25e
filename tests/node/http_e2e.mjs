// SPEC §2 end to end through the real server: bind a device, submit the bundled walk signed by the
// device key, and check the attestation with ethers and eth-sig-util (not with the project's code), its
// episodeHash against an independent JS implementation of §4.1, its inclusion proof against the signed
// checkpoint with the project's verifier (`hanctl log verify`) and an independent RFC 9162 verifier.
//   node tests/node/http_e2e.mjs HANCTL
import { execFileSync, spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { TypedDataEncoder, Wallet, verifyTypedData } from "ethers";
import { SignTypedDataVersion, recoverTypedSignature } from "@metamask/eth-sig-util";
import { call, gatewayDomain, signDeviceBinding, signEpisode } from "../../examples/han_client.mjs";
import { WALK_CSV, check, finish, leafHashOf, metricValue, rootFromInclusion, startGateway } from "./gateway_fixture.mjs";

const hanctl = process.argv[2];
const gw = await startGateway(hanctl);
const { base } = gw;
const ingest = gw.keys.ingest, admin = gw.keys.admin;

function signerOf(td, sig) {
  const { EIP712Domain, ...types } = td.types;
  return verifyTypedData(td.domain, types, td.message, sig);
}
function digestOf(td) {
  const { EIP712Domain, ...types } = td.types;
  return TypedDataEncoder.hash(td.domain, types, td.message);
}

try {
  const domain = await gatewayDomain(base);
  const contributor = Wallet.createRandom(), device = Wallet.createRandom();
  const now = Math.floor(Date.now() / 1000);

  const binding = await signDeviceBinding(domain, contributor, device.address, now);
  const bound = await call(base, "POST", "/v1/devices", { body: binding, key: ingest });
  check(bound.status === 201, `POST /v1/devices → 201 (got ${bound.status} ${bound.text})`);

  const csv = fs.readFileSync(WALK_CSV, "utf8");
  const episode = await signEpisode(domain, device, {
    contributor: contributor.address, task: "walk_forward", csv, fps: 30, capturedAt: now,
    scores: { V1: 0.9, V2: 0.8, V3: 0.7 }, diversity: 0.5,
  });
  const res = await call(base, "POST", "/v1/episodes", { body: episode, key: ingest });
  check(res.status === 201, `POST /v1/episodes → 201 (got ${res.status} ${res.text.slice(0, 400)})`);
  const att = res.body;
  const td = att.typedData, sig = att.signatures[0];
  check(td.primaryType === "MotionAttestation", "typed data is a MotionAttestation");
  check(td.message.episodeHash === episode.episodeHash, `the gateway's episodeHash equals the JS §4.1 hash (${td.message.episodeHash} vs ${episode.episodeHash})`);
  check(td.message.contributor.toLowerCase() === contributor.address.toLowerCase(), "attestation names the contributor");
  check(signerOf(td, sig) === gw.oracle, `ethers verifyTypedData recovers the oracle (${gw.oracle})`);
  const metamask = recoverTypedSignature({ data: td, signature: sig, version: SignTypedDataVersion.V4 });
  check(metamask.toLowerCase() === gw.oracle.toLowerCase(), `eth-sig-util recovers the oracle (got ${metamask})`);
  check(digestOf(td) === att.digest, "digest equals ethers' TypedDataEncoder.hash");
  check(att.band >= 1 && att.band <= 5 && att.band === td.message.band, `band ${att.band} is an accepted band, as signed`);

  // A checkpoint now (admin), then the attestation's proof against it.
  const made = await call(base, "POST", "/v1/log/checkpoint", { key: admin });
  check(made.status === 200 || made.status === 201, `POST /v1/log/checkpoint → 200/201 (got ${made.status} ${made.text})`);
  const cp = (await call(base, "GET", "/v1/log/checkpoint")).body;
  check(signerOf(cp.typedData, cp.signatures[0]) === gw.oracle, "the checkpoint is signed by the oracle");
  check(cp.treeSize === 1 && cp.typedData.message.rootHash === cp.rootHash, "checkpoint covers the one leaf");
  const again = await call(base, "GET", `/v1/attestations/${episode.episodeHash}`);
  check(again.status === 200 && again.body.digest === att.digest, "GET /v1/attestations/{hash} answers the same attestation");
  const proof = again.body.inclusionProof;
  check(proof.tree_size === cp.treeSize && proof.root === cp.rootHash, "the served proof is against the newest checkpoint");
  check(proof.leaf_hash === leafHashOf(att.digest), "leaf hash = SHA-256(0x00 ‖ digest)");
  check(rootFromInclusion(proof.leaf_index, proof.tree_size, proof.leaf_hash, proof.proof) === cp.rootHash,
        "independent RFC 9162 verifier: the proof leads to the checkpoint's root");
  const served = await call(base, "GET", `/v1/log/proof/inclusion?index=${att.logIndex}&size=${cp.treeSize}`);
  check(JSON.stringify(served.body) === JSON.stringify(proof), "GET /v1/log/proof/inclusion gives the same document");

  // The project's verifier on the same document, against the checkpoint's root; and a wrong root fails.
  const proofFile = path.join(gw.dataDir, "proof.json");
  fs.writeFileSync(proofFile, JSON.stringify(proof));
  const ok = spawnSync(hanctl, ["log", "verify", "--proof", proofFile, "--root", cp.rootHash]);
  check(ok.status === 0 && ok.stdout.toString().trim() === "ok", `hanctl log verify accepts it (${ok.stderr})`);
  const bad = spawnSync(hanctl, ["log", "verify", "--proof", proofFile, "--root", "0x" + "11".repeat(32)]);
  check(bad.status === 1, "hanctl log verify refuses another root");

  const replay = await call(base, "POST", "/v1/episodes", { body: episode, key: ingest });
  check(replay.status === 200 && replay.body.digest === att.digest, `the same episode again → 200, same attestation (got ${replay.status})`);
  const metrics = (await call(base, "GET", "/metrics")).text;
  check(metricValue(metrics, "han_oracle_signatures_made") === 2, "two signatures made: one attestation, one checkpoint");
  check(/han_episodes_total\{band="\d",status="201"\} 1/.test(metrics), "episodes by band counted");
  check(/han_episode_mpjpe_mm_count 1/.test(metrics), "MPJPE histogram observed the episode");
} finally {
  const { code } = await gw.stop({ keep: true });
  check(code === 0, `serve exits 0 on SIGTERM (got ${code})`);
  const dbCheck = spawnSync(hanctl, ["db", "check", "--db", gw.db]);
  check(dbCheck.status === 0, `hanctl db check passes after shutdown: ${dbCheck.stdout}${dbCheck.stderr}`);
  fs.rmSync(gw.dataDir, { recursive: true, force: true });
}
finish("http_e2e");
