#!/usr/bin/env node
// Signs and submits a real episode to a running gateway, then checks the attestation with ethers:
//   node examples/submit_episode.mjs --url http://127.0.0.1:8740 --key INGEST_KEY \
//        [--motion robots/unitree_g1/samples/walk_0.5.csv] [--fps 30] [--task walk_forward]
// With --write-bodies DIR it only writes binding.json and episode.json (signed, for the curl flow).
// The contributor and device keys are fresh random wallets unless --contributor-key/--device-key are given.
// A CSV keeps no frame rate: give --fps 60 for the 60-fps G1 Moves clips (read at 30 they are another,
// slower motion). An episode is its motion: the same file again is the same episode (200, the stored
// attestation, whoever sends it); --fresh-copy 1 moves the whole motion to a random spot of the floor
// (root x, y shifted by up to 1 m: the same physics, a new episodeHash), as scripts/run.sh does each run.
import fs from "node:fs";
import path from "node:path";
import { verifyTypedData } from "ethers";
import { Wallet, call, gatewayDomain, signDeviceBinding, signEpisode } from "./han_client.mjs";

function args(argv) {
  const out = { url: "http://127.0.0.1:8740", motion: new URL("../robots/unitree_g1/samples/walk_0.5.csv", import.meta.url).pathname, fps: 30, task: "walk_forward" };
  for (let i = 2; i < argv.length; i += 2) out[argv[i].replace(/^--/, "").replace(/-([a-z])/g, (_, c) => c.toUpperCase())] = argv[i + 1];
  out.fps = Number(out.fps);
  return out;
}

// The same motion elsewhere on the (flat, uniform) floor: every frame's root x and y plus one random offset.
function relocated(csv) {
  const dx = Math.random() * 2 - 1, dy = Math.random() * 2 - 1;
  return csv.split("\n").map((line) => {
    if (line.trim() === "") return line;
    const v = line.split(",");
    v[0] = String(Number(v[0]) + dx);
    v[1] = String(Number(v[1]) + dy);
    return v.join(",");
  }).join("\n");
}

async function main() {
  const a = args(process.argv);
  const domain = await gatewayDomain(a.url);
  const contributor = a.contributorKey ? new Wallet(a.contributorKey) : Wallet.createRandom();
  const device = a.deviceKey ? new Wallet(a.deviceKey) : Wallet.createRandom();
  const now = Math.floor(Date.now() / 1000);
  const binding = await signDeviceBinding(domain, contributor, device.address, now);
  const csv = fs.readFileSync(a.motion, "utf8");
  const episode = await signEpisode(domain, device, {
    contributor: contributor.address, task: a.task, csv: a.freshCopy === "1" ? relocated(csv) : csv, fps: a.fps,
    capturedAt: now, scores: { V1: 0.9, V2: 0.85, V3: 0.8 }, diversity: 0.5,
  });
  if (a.writeBodies) {
    fs.mkdirSync(a.writeBodies, { recursive: true });
    fs.writeFileSync(path.join(a.writeBodies, "binding.json"), JSON.stringify(binding));
    fs.writeFileSync(path.join(a.writeBodies, "episode.json"), JSON.stringify(episode));
    console.log(JSON.stringify({ contributor: contributor.address, device: device.address, episodeHash: episode.episodeHash }));
    return;
  }
  const bound = await call(a.url, "POST", "/v1/devices", { body: binding, key: a.key });
  console.error(`POST /v1/devices → ${bound.status}`);
  if (bound.status >= 300) throw new Error(bound.text);
  const res = await call(a.url, "POST", "/v1/episodes", { body: episode, key: a.key });
  console.error(`POST /v1/episodes → ${res.status}`);
  if (res.status !== 201 && res.status !== 200) throw new Error(res.text);
  const td = res.body.typedData;
  const { EIP712Domain, ...types } = td.types;
  const signer = verifyTypedData(td.domain, types, td.message, res.body.signatures[0]);
  console.log(JSON.stringify({ episodeHash: episode.episodeHash, band: res.body.band, logIndex: res.body.logIndex, signer }, null, 2));
}

main().catch((e) => { console.error(`submit_episode: ${e.message}`); process.exit(1); });
