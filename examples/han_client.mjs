// A small client of the Humanoid Network oracle gateway, written from docs/openapi.yaml with ethers@6
// only: the SPEC §4.1 episodeHash of a CSV motion, the DeviceBinding and EpisodeSubmission typed data
// and their signatures, and the requests. The tests (tests/node/*e2e*) and scripts/run.sh use it.
import { Wallet, getBytes, keccak256, id as keccakText } from "ethers";

export const TYPES = {
  DeviceBinding: [
    { name: "device", type: "address" },
    { name: "contributor", type: "address" },
    { name: "boundAt", type: "uint64" },
  ],
  EpisodeSubmission: [
    { name: "episodeHash", type: "bytes32" },
    { name: "contributor", type: "address" },
    { name: "taskId", type: "bytes32" },
    { name: "capturedAt", type: "uint64" },
  ],
};
const EIP712_DOMAIN = [
  { name: "name", type: "string" },
  { name: "version", type: "string" },
  { name: "chainId", type: "uint256" },
  { name: "verifyingContract", type: "address" },
];

// SPEC §4.1 canonical bytes of a CSV motion (LAFAN1→G1 convention: x,y,z,qx,qy,qz,qw, then the joints),
// with the gateway's quaternion rule: renormalised only when |q|² is off by more than 1e-14 (validator/src/motion_validate.cpp).
export function episodeHashFromCsv(text, fps) {
  const rows = text.split("\n").map((l) => l.trim()).filter((l) => l.length > 0).map((l) => l.split(",").map(Number));
  const joints = rows[0].length - 7;
  const buf = Buffer.alloc(9 + 16 + rows.length * (7 + joints) * 8);
  buf.write("HNMOTION1", 0, "ascii");
  let o = 9;
  for (const v of [rows.length, Math.round(fps * 1000), joints, 0]) { buf.writeUInt32BE(v, o); o += 4; }
  for (const r of rows) {
    let q = [r[6], r[3], r[4], r[5]];  // wxyz
    const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (Math.abs(n2 - 1) > 1e-14) { const n = Math.sqrt(n2); q = q.map((c) => c / n); }
    for (const v of [r[0], r[1], r[2], ...q, ...r.slice(7)]) { buf.writeDoubleBE(v, o); o += 8; }
  }
  return keccak256(buf);
}

export const taskId = (name) => keccakText(name);

/// The eth_signTypedData_v4 document of `primaryType` (what the gateway and wallets exchange).
export function typedData(domain, primaryType, message) {
  return { types: { EIP712Domain: EIP712_DOMAIN, [primaryType]: TYPES[primaryType] }, primaryType, domain, message };
}

/// {typedData, signature} for POST /v1/devices: the contributor binds the device.
export async function signDeviceBinding(domain, contributor, deviceAddress, boundAt) {
  const message = { device: deviceAddress, contributor: contributor.address, boundAt };
  const signature = await contributor.signTypedData(domain, { DeviceBinding: TYPES.DeviceBinding }, message);
  return { typedData: typedData(domain, "DeviceBinding", message), signature };
}

/// The POST /v1/episodes body for a CSV motion, the EpisodeSubmission signed by the device key.
export async function signEpisode(domain, device, { contributor, task, csv, fps, capturedAt, scores, diversity, robot = "unitree_g1" }) {
  const episodeHash = episodeHashFromCsv(csv, fps);
  const message = { episodeHash, contributor, taskId: taskId(task), capturedAt };
  const submissionSignature = await device.signTypedData(domain, { EpisodeSubmission: TYPES.EpisodeSubmission }, message);
  return { robot, task, contributor, capturedAt, motionCsv: csv, fps, episodeHash, submissionSignature, scores, diversity };
}

/// One JSON request; resolves {status, body, headers} (never throws on HTTP errors).
export async function call(base, method, path, { body, key } = {}) {
  const headers = {};
  if (key) headers.authorization = `Bearer ${key}`;
  if (body !== undefined) headers["content-type"] = "application/json";
  const res = await fetch(base + path, { method, headers, body: body === undefined ? undefined : typeof body === "string" ? body : JSON.stringify(body) });
  const text = await res.text();
  let json = null;
  try { json = JSON.parse(text); } catch { json = null; }
  return { status: res.status, body: json, text, headers: res.headers };
}

/// The domain the gateway signs under (from GET /healthz).
export async function gatewayDomain(base) {
  const r = await call(base, "GET", "/healthz");
  if (r.status !== 200) throw new Error(`healthz answered ${r.status}`);
  return r.body.domain;
}

export { Wallet, getBytes };
