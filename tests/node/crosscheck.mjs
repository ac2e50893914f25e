// Independent cross-check of hanctl against ethers@6, @metamask/eth-sig-util and viem (run by CTest, label
// `node`): usage `node tests/node/crosscheck.mjs PATH/TO/hanctl [--docs N] [--seed S]`.
//
// Both directions: hanctl's hashes and signatures equal all three libraries', the libraries recover
// hanctl's signer, hanctl verifies what ethers signed, and hanctl rejects what the libraries reject.
// Also keystores both ways and an EIP-1559 transaction parsed by ethers.Transaction.from.
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

let ethers, sigUtil, viem, viemAccounts, gen;
try {
  ({ ethers } = await import("ethers"));
  sigUtil = await import("@metamask/eth-sig-util");
  viem = await import("viem");
  viemAccounts = await import("viem/accounts");
  gen = await import("./gen_typed_data.mjs");
} catch (e) {
  console.error("node_crosscheck: FAILED: the npm reference libraries are missing (" + e.message + ").\n" +
                "Run `npm ci` in the repository root (scripts/setup.sh does it when package-lock.json exists).");
  process.exit(1);
}

const args = process.argv.slice(2);
const HANCTL = args[0];
const opt = (name, dflt) => (args.includes(name) ? Number(args[args.indexOf(name) + 1]) : dflt);
const DOCS = opt("--docs", 320);
const SEED = opt("--seed", 712);
if (!HANCTL || !fs.existsSync(HANCTL)) {
  console.error("usage: node crosscheck.mjs PATH/TO/hanctl [--docs N] [--seed S]");
  process.exit(2);
}

const failures = [];
const counts = {};
const count = (k) => (counts[k] = (counts[k] ?? 0) + 1);
function check(ok, what, detail) {
  count(ok ? "pass" : "fail");
  if (!ok) failures.push(`${what}: ${typeof detail === "string" ? detail : JSON.stringify(detail)}`.slice(0, 1500));
  return ok;
}

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "han-crosscheck-"));
process.on("exit", () => fs.rmSync(tmp, { recursive: true, force: true }));

function hanctl(argv, input = "") {
  const r = spawnSync(HANCTL, argv, { input, encoding: "utf8", maxBuffer: 1 << 28 });
  if (r.error) throw r.error;
  return r;
}
function hanctlBatch(argv, objects) {
  const r = hanctl(argv, objects.map((o) => JSON.stringify(o)).join("\n") + "\n");
  if (r.status !== 0) throw new Error(`hanctl ${argv.join(" ")} failed: ${r.stderr}`);
  const lines = r.stdout.trim().split("\n").map((l) => JSON.parse(l));
  if (lines.length !== objects.length) throw new Error(`hanctl ${argv[0]}: ${lines.length} results for ${objects.length}`);
  return lines;
}
function writePrivate(name, text) {
  const p = path.join(tmp, name);
  fs.writeFileSync(p, text, { mode: 0o600 });
  return p;
}

// ---- library views of one document ----

/** Integers as BigInt (what viem and eth-sig-util take), walking the types. */
function normalise(type, value, types) {
  const arr = gen.splitArray(type);
  if (arr) return value.map((v) => normalise(arr.element, v, types));
  if (types[type]) return Object.fromEntries(types[type].map((f) => [f.name, normalise(f.type, value[f.name], types)]));
  if (/^u?int\d+$/.test(type)) return ethers.getBigInt(value);
  return value;
}
function views(doc, domainFields) {
  const structs = Object.fromEntries(Object.entries(doc.types).filter(([k]) => k !== "EIP712Domain"));
  const domainTypes = { EIP712Domain: domainFields };
  const nDomain = normalise("EIP712Domain", doc.domain, domainTypes);
  const nMessage = normalise(doc.primaryType, doc.message, structs);
  return {
    structs,
    full: { types: { ...domainTypes, ...structs }, primaryType: doc.primaryType, domain: nDomain, message: nMessage },
  };
}

const libs = {
  ethers: (doc, v) => ({
    digest: ethers.TypedDataEncoder.hash(doc.domain, v.structs, doc.message),
    domainSeparator: ethers.TypedDataEncoder.hashDomain(doc.domain),
    structHash: ethers.TypedDataEncoder.from(v.structs).hash(doc.message),
  }),
  ethSigUtil: (doc, v) => ({
    digest: ethers.hexlify(sigUtil.TypedDataUtils.eip712Hash(v.full, sigUtil.SignTypedDataVersion.V4)),
    domainSeparator: ethers.hexlify(sigUtil.TypedDataUtils.eip712DomainHash(v.full, sigUtil.SignTypedDataVersion.V4)),
    structHash: ethers.hexlify(sigUtil.TypedDataUtils.hashStruct(v.full.primaryType, v.full.message, v.full.types,
                                                                 sigUtil.SignTypedDataVersion.V4)),
  }),
  viem: (doc, v) => ({
    digest: viem.hashTypedData(v.full),
    domainSeparator: viem.hashDomain({ domain: v.full.domain, types: v.full.types }),
    structHash: viem.hashStruct({ data: v.full.message, primaryType: v.full.primaryType, types: v.full.types }),
  }),
};

// ---- 1. random documents: hashes ----

const r = gen.rng(SEED);
const docs = [];
for (let i = 0; i < DOCS; i++) docs.push(gen.randomDocument(r, i));
const hashes = hanctlBatch(["hash-typed", "--batch"], docs.map((d) => d.doc));
docs.forEach((d, i) => {
  const h = hashes[i];
  if (!check(!h.error, `doc ${i}: hanctl refused a valid document`, { error: h.error, doc: d.doc })) return;
  const v = views(d.doc, d.domainFields);
  for (const [name, lib] of Object.entries(libs)) {
    let want;
    try {
      want = lib(d.doc, v);
    } catch (e) {
      check(false, `doc ${i}: ${name} threw on a document hanctl accepted`, e.message);
      continue;
    }
    for (const k of ["digest", "domainSeparator", "structHash"])
      check(want[k] === h[k], `doc ${i}: ${k} differs from ${name}`, { hanctl: h[k], [name]: want[k], doc: d.doc });
  }
});

// ---- 2. keys: an ethers keystore used by hanctl, signatures both directions ----

const wallet = new ethers.Wallet(ethers.hexlify(r.bytes(32)));
const password = "pw-" + ethers.hexlify(r.bytes(8));
const passwordFile = writePrivate("pw", password);
const ethersKeystore = writePrivate("ethers.json",
  ethers.encryptKeystoreJsonSync({ address: wallet.address, privateKey: wallet.privateKey }, password,
                                 { scrypt: { N: 1024 } }));
const viemAccount = viemAccounts.privateKeyToAccount(wallet.privateKey);
const signed = hanctlBatch(["sign-typed", "--batch", "--keystore", ethersKeystore, "--password-file", passwordFile],
                           docs.map((d) => d.doc));
const ethersSigs = [];
for (let i = 0; i < DOCS; i++) {
  const { doc, domainFields } = docs[i];
  const s = signed[i];
  const v = views(doc, domainFields);
  if (!check(!s.error && s.signer === wallet.address, `doc ${i}: hanctl sign with the ethers keystore`, s)) continue;
  const ethersSig = await wallet.signTypedData(doc.domain, v.structs, doc.message);
  ethersSigs.push({ i, sig: ethersSig });
  const utilSig = sigUtil.signTypedData({ privateKey: Buffer.from(wallet.privateKey.slice(2), "hex"), data: v.full,
                                          version: sigUtil.SignTypedDataVersion.V4 });
  const viemSig = await viemAccount.signTypedData(v.full);
  check(s.signature === ethersSig, `doc ${i}: signature differs from ethers`, { hanctl: s.signature, ethersSig });
  check(s.signature === utilSig, `doc ${i}: signature differs from eth-sig-util`, { hanctl: s.signature, utilSig });
  check(s.signature === viemSig, `doc ${i}: signature differs from viem`, { hanctl: s.signature, viemSig });
  check(ethers.verifyTypedData(doc.domain, v.structs, doc.message, s.signature) === wallet.address,
        `doc ${i}: ethers does not recover hanctl's signer`, s);
  check(sigUtil.recoverTypedSignature({ data: v.full, signature: s.signature, version: sigUtil.SignTypedDataVersion.V4 })
          === wallet.address.toLowerCase(), `doc ${i}: eth-sig-util does not recover hanctl's signer`, s);
  check(await viem.recoverTypedDataAddress({ ...v.full, signature: s.signature }) === wallet.address,
        `doc ${i}: viem does not recover hanctl's signer`, s);
}
const verified = hanctlBatch(["verify", "--batch"], ethersSigs.map(({ i, sig }) =>
  ({ typedData: docs[i].doc, signature: sig, expectSigner: wallet.address })));
verified.forEach((res, k) => check(res.valid === true && res.signer === wallet.address,
                                   `doc ${ethersSigs[k].i}: hanctl does not verify ethers' signature`, res));

// ---- 3. rejections: hanctl refuses whatever a library refuses ----

function libraryRejections(doc, domainFields) {
  const refused = [];
  let v;
  try {
    v = views(doc, domainFields);
  } catch {
    return ["normalise"];  // not even an integer: every library refuses
  }
  for (const [name, lib] of Object.entries(libs)) {
    try {
      lib(doc, v);
    } catch {
      refused.push(name);
    }
  }
  return refused;
}
const single = (type, value) => ({
  doc: { types: { T: [{ name: "x", type }] }, primaryType: "T", domain: { name: "neg" }, message: { x: value } },
  domainFields: [{ name: "name", type: "string" }],
});
const negatives = [];
for (const t of gen.ATOMIC.filter((t) => /^u?int\d+$/.test(t))) {
  const [lo, hi] = gen.intRange(t);
  negatives.push({ what: `${t} = max+1`, ...single(t, (hi + 1n).toString()) });
  negatives.push({ what: `${t} = min-1`, ...single(t, (lo - 1n).toString()) });
}
for (const n of [1, 4, 20, 32]) negatives.push({ what: `bytes${n} too short`, ...single(`bytes${n}`, ethers.hexlify(r.bytes(n - 1))) });
negatives.push({ what: "bytes32 too long", ...single("bytes32", ethers.hexlify(r.bytes(33))) });
negatives.push({ what: "uint8[3] with 2 items", ...single("uint8[3]", [1, 2]) });
negatives.push({ what: "uint8[2][] inner length", ...single("uint8[2][]", [[1, 2], [3]]) });
negatives.push({ what: "bad address checksum", ...single("address", "0xCD2a3d9F938E13CD947Ec05AbC7FE734Df8DD827") });
negatives.push({ what: "address too short", ...single("address", "0x1234") });
negatives.push({ what: "fractional integer", ...single("uint32", 1.5) });
const withUnused = single("uint8", 1);
withUnused.doc.types.Unused = [{ name: "y", type: "uint8" }];
negatives.push({ what: "unused type", ...withUnused });
const undefinedType = single("Missing", {});
negatives.push({ what: "undefined type", ...undefinedType });
// An upper-case 0X prefix: viem refuses it for bytesN and addresses (ethers takes it), so hanctl must too.
negatives.push({ what: "0X bytes32", ...single("bytes32", "0X" + "11".repeat(32)) });
negatives.push({ what: "0X bytes4", ...single("bytes4", "0X12345678") });
negatives.push({ what: "0X address", ...single("address", "0Xcd2a3d9f938e13cd947ec05abc7fe734df8dd826") });
const results = hanctlBatch(["hash-typed", "--batch"], negatives.map((n) => n.doc));
negatives.forEach((n, k) => {
  const refused = libraryRejections(n.doc, n.domainFields);
  check(refused.length > 0, `negative "${n.what}": no library refuses it (test is not meaningful)`, n.doc);
  check(!!results[k].error, `negative "${n.what}": refused by ${refused.join(", ")} but hanctl accepted it`, n.doc);
});
counts.negatives = negatives.length;
// "0X…" bytes: no library throws, but they disagree on its digest (ethers reads hex, viem does not): no single
// answer exists, so hanctl refuses it.
{
  const upper = single("bytes", "0X1234");
  const v = views(upper.doc, upper.domainFields);
  const digests = new Set(Object.values(libs).map((lib) => {
    try {
      return lib(upper.doc, v).digest;
    } catch {
      return "refused";
    }
  }));
  check(digests.size > 1, `"0X bytes": every library gives one digest (test is not meaningful)`, [...digests]);
  const [h] = hanctlBatch(["hash-typed", "--batch"], [upper.doc]);
  check(!!h.error, `"0X bytes": the libraries disagree on its digest but hanctl accepted it`, h);
}

// High-s: same (r, n−s) with v flipped; ethers refuses it, so must hanctl.
const N = ethers.getBigInt("0xFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFEBAAEDCE6AF48A03BBFD25E8CD0364141");
const highS = ethersSigs.slice(0, 40).map(({ i, sig }) => {
  const s = ethers.Signature.from(sig);
  const hs = ethers.toBeHex(N - ethers.getBigInt(s.s), 32).slice(2);
  const v = (s.v === 27 ? 28 : 27).toString(16);
  return { i, sig: s.r + hs + v };
});
const highRes = hanctlBatch(["verify", "--batch"], highS.map(({ i, sig }) => ({ typedData: docs[i].doc, signature: sig })));
highS.forEach(({ i, sig }, k) => {
  const v = views(docs[i].doc, docs[i].domainFields);
  let ethersRefuses = false;
  try {
    ethers.verifyTypedData(docs[i].doc.domain, v.structs, docs[i].doc.message, sig);
  } catch {
    ethersRefuses = true;
  }
  check(ethersRefuses, `doc ${i}: ethers accepted a high-s signature`, sig);
  check(highRes[k].valid === false && /invalid_signature/.test(highRes[k].reason),
        `doc ${i}: hanctl accepted a high-s signature`, highRes[k]);
});

// A 0X-prefixed signature: eth-sig-util refuses it, so must hanctl.
{
  const { i, sig } = ethersSigs[0];
  const upper = "0X" + sig.slice(2);
  let utilRefuses = false;
  try {
    sigUtil.recoverTypedSignature({ data: views(docs[i].doc, docs[i].domainFields).full, signature: upper,
                                    version: sigUtil.SignTypedDataVersion.V4 });
  } catch {
    utilRefuses = true;
  }
  check(utilRefuses, "eth-sig-util accepted a 0X-prefixed signature (test is not meaningful)", upper);
  const [res] = hanctlBatch(["verify", "--batch"], [{ typedData: docs[i].doc, signature: upper }]);
  check(res.valid === false && /invalid_signature/.test(res.reason), "hanctl accepted a 0X-prefixed signature", res);
}

// ---- 4. the normal (non-batch) subcommands on a sample ----

for (let i = 0; i < 5; i++) {
  const file = writePrivate(`doc${i}.json`, JSON.stringify(docs[i].doc));
  const h = hanctl(["hash-typed", file]);
  check(h.status === 0 && JSON.parse(h.stdout).digest === hashes[i].digest, `doc ${i}: hash-typed FILE`, h.stderr);
  const s = hanctl(["sign-typed", file, "--keystore", ethersKeystore, "--password-file", passwordFile]);
  check(s.status === 0 && JSON.parse(s.stdout).signature === signed[i].signature, `doc ${i}: sign-typed FILE`, s.stderr);
  const ok = hanctl(["verify", file, "--signature", signed[i].signature, "--expect-signer", wallet.address]);
  check(ok.status === 0 && JSON.parse(ok.stdout).valid === true, `doc ${i}: verify FILE`, ok.stdout + ok.stderr);
  const bad = hanctl(["verify", "-", "--signature", highS[i]?.sig ?? "0x00"], JSON.stringify(docs[highS[i]?.i ?? i].doc));
  check(bad.status === 1 && JSON.parse(bad.stdout).valid === false, `doc ${i}: verify - (high-s) must exit 1`, bad.stdout);
}

// ---- 5. keystores: hanctl's decrypts in ethers ----

const hanKeystore = path.join(tmp, "han.json");
const gen1 = hanctl(["keygen", "--out", hanKeystore, "--scrypt-n", "1024", "--password-file", passwordFile]);
if (check(gen1.status === 0, "hanctl keygen", gen1.stderr)) {
  const address = gen1.stdout.trim();
  check((fs.statSync(hanKeystore).mode & 0o777) === 0o600, "hanctl keystore mode is 0600", fs.statSync(hanKeystore).mode);
  const w = ethers.Wallet.fromEncryptedJsonSync(fs.readFileSync(hanKeystore, "utf8"), password);
  check(w.address === address, "ethers decrypts hanctl's keystore to the printed address", { address, ethers: w.address });
  let wrongRefused = false;
  try {
    ethers.Wallet.fromEncryptedJsonSync(fs.readFileSync(hanKeystore, "utf8"), password + "x");
  } catch {
    wrongRefused = true;
  }
  check(wrongRefused, "ethers refuses hanctl's keystore with a wrong password", "");
}

// ---- 6. EIP-1559 transactions signed by hanctl, parsed by ethers.Transaction.from ----

for (let k = 0; k < 12; k++) {
  const fields = {
    chainId: [1, 84532, 31337, 8453][k % 4],
    nonce: k === 0 ? 0 : r.int(1 << 30),
    maxPriorityFeePerGas: (ethers.getBigInt(ethers.hexlify(r.bytes(5)))).toString(),
    maxFeePerGas: "0x" + ethers.getBigInt(ethers.hexlify(r.bytes(6))).toString(16),
    gasLimit: 21000 + r.int(3_000_000),
    to: k % 5 === 4 ? null : ethers.getAddress(ethers.hexlify(r.bytes(20))),
    value: k % 3 === 0 ? "0" : ethers.getBigInt(ethers.hexlify(r.bytes(1 + r.int(32)))).toString(),
    data: ethers.hexlify(r.bytes(r.int(3) === 0 ? 0 : r.int(200))),
    accessList: k % 2 ? [] : [{ address: ethers.getAddress(ethers.hexlify(r.bytes(20))),
                                storageKeys: Array.from({ length: r.int(3) }, () => ethers.hexlify(r.bytes(32))) }],
  };
  const out = hanctl(["tx-sign", "-", "--keystore", ethersKeystore, "--password-file", passwordFile], JSON.stringify(fields));
  if (!check(out.status === 0, `tx ${k}: hanctl tx-sign`, out.stderr)) continue;
  const res = JSON.parse(out.stdout);
  const tx = ethers.Transaction.from(res.raw);
  const want = { ...fields, type: 2, from: wallet.address };
  check(tx.type === 2 && tx.from === want.from, `tx ${k}: sender`, { from: tx.from, want: want.from });
  check(tx.hash === res.hash, `tx ${k}: hash`, { ethers: tx.hash, hanctl: res.hash });
  check(tx.chainId === BigInt(want.chainId) && tx.nonce === want.nonce && tx.gasLimit === BigInt(want.gasLimit) &&
        tx.maxPriorityFeePerGas === ethers.getBigInt(want.maxPriorityFeePerGas) &&
        tx.maxFeePerGas === ethers.getBigInt(want.maxFeePerGas) && tx.to === want.to &&
        tx.value === ethers.getBigInt(want.value) && tx.data === want.data &&
        JSON.stringify(tx.accessList) === JSON.stringify(want.accessList),
        `tx ${k}: fields differ`, { ethers: tx.toJSON(), want });
  const mine = ethers.Transaction.from({ ...fields, type: 2 });
  mine.signature = wallet.signingKey.sign(mine.unsignedHash);
  check(mine.serialized === res.raw, `tx ${k}: raw differs from ethers' own signing`, { ethers: mine.serialized, hanctl: res.raw });
}

// ---- episodeHash: the example client (examples/han_client.mjs) against hanctl hash-motion ----
// The same canonical bytes, the quaternion rule included: |q|² off by 0 to 1e-10, on both sides of the
// 1e-14 under which a quaternion keeps its bits (a segment or a fake written by hanctl lands there).
{
  const { episodeHashFromCsv } = await import("../../examples/han_client.mjs");
  const { WALK_CSV } = await import("./gateway_fixture.mjs");
  const walk = fs.readFileSync(WALK_CSV, "utf8").trim().split("\n").slice(0, 40).map((l) => l.split(",").map(Number));
  for (const off of [0, 2e-15, 8e-15, 5e-14, 1e-10]) {
    const s = Math.sqrt(1 + off);
    const csv = walk.map((r) => r.map((v, c) => (c >= 3 && c <= 6 ? v * s : v)).join(",")).join("\n") + "\n";
    const file = path.join(tmp, `quat_${off}.csv`);
    fs.writeFileSync(file, csv);
    for (const fps of [30, 60]) {
      const out = hanctl(["hash-motion", file, "--fps", String(fps)]);
      check(out.status === 0 && out.stdout.trim() === episodeHashFromCsv(csv, fps),
            `episodeHash, |q|² off by ${off} at ${fps} fps: han_client ${episodeHashFromCsv(csv, fps)}`, out.stdout + out.stderr);
    }
  }
}

// ---- report ----

if (failures.length) {
  console.error(`node_crosscheck: FAILED ${failures.length} of ${counts.pass + counts.fail} checks; first ones:`);
  for (const f of failures.slice(0, 20)) console.error("  - " + f);
  process.exit(1);
}
console.log(`node_crosscheck: OK — ${counts.pass} checks over ${DOCS} random documents (seed ${SEED}), ` +
            `${counts.negatives} rejection cases, ${highS.length} high-s signatures, 12 transactions, keystores both ways ` +
            `(ethers ${ethers.version}).`);
