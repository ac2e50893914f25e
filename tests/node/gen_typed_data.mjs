// Seeded generator of random eth_signTypedData_v4 documents for the cross-check: random nested struct
// types (a DAG, every type used), arrays of structs, nested fixed/dynamic arrays, every intN/uintN/bytesN
// size, unicode strings, empty arrays, integers as numbers, decimal and hex strings.
import { ethers } from "ethers";

/** mulberry32: small, fast, deterministic. */
export function rng(seed) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const r = {
    next,
    int: (n) => Math.floor(next() * n),
    pick: (xs) => xs[Math.floor(next() * xs.length)],
    chance: (p) => next() < p,
    bytes: (n) => {
      const b = new Uint8Array(n);
      for (let i = 0; i < n; i++) b[i] = Math.floor(next() * 256);
      return b;
    },
  };
  return r;
}

const SIZES = Array.from({ length: 32 }, (_, i) => (i + 1) * 8);
export const ATOMIC = [
  "bool", "address", "string", "bytes",
  ...SIZES.map((n) => `uint${n}`), ...SIZES.map((n) => `int${n}`),
  ...Array.from({ length: 32 }, (_, i) => `bytes${i + 1}`),
];
const NAME_POOL = ["Alpha", "beta", "Zeta", "Mid", "_under", "Q", "omega", "Item", "Node", "leaf", "A", "z"];
const STRING_PIECES = ["", "héllo", "日本語テキスト", "😀🚀🦾", "a\u0301", "line\nbreak", "\"quoted\"", "back\\slash",
                       "Ωμέγα", "עברית", "\t", " ", "0x1234", "null"];

function randomString(r) {
  let s = "";
  const parts = r.int(4);
  for (let i = 0; i < parts; i++) {
    if (r.chance(0.6)) s += r.pick(STRING_PIECES);
    else {
      // A random code point outside the surrogate range (BMP or astral).
      let cp = r.chance(0.8) ? r.int(0xd800) : 0x10000 + r.int(0xfffff);
      if (cp === 0) cp = 0x41;
      s += String.fromCodePoint(cp);
    }
  }
  return s;
}

export function intRange(type) {
  const signed = type.startsWith("int");
  const bits = BigInt(type.replace(/^u?int/, ""));
  return signed ? [-(1n << (bits - 1n)), (1n << (bits - 1n)) - 1n] : [0n, (1n << bits) - 1n];
}

/** A JSON form of an integer, as a wallet might send it. */
export function intJson(r, v) {
  const safe = v <= BigInt(Number.MAX_SAFE_INTEGER) && v >= -BigInt(Number.MAX_SAFE_INTEGER);
  const form = r.int(3);
  if (safe && form === 0) return Number(v);
  if (form === 1) return v.toString();
  return v < 0n ? "-0x" + (-v).toString(16) : "0x" + v.toString(16);
}

function randomInt(r, type) {
  const [lo, hi] = intRange(type);
  const choice = r.int(7);
  if (choice === 0) return lo;
  if (choice === 1) return hi;
  if (choice === 2) return 0n;
  if (choice === 3) return lo < 0n ? -1n : 1n;
  const span = hi - lo + 1n;
  const raw = BigInt(ethers.hexlify(r.bytes(33)));
  return lo + (raw % span);
}

function randomAddress(r) {
  const a = ethers.getAddress(ethers.hexlify(r.bytes(20)));
  return r.chance(0.3) ? a.toLowerCase() : a;
}

/** Splits `T[2][]` into the element type and the outermost length (null for dynamic). */
export function splitArray(type) {
  const m = type.match(/^(.*)\[(\d*)\]$/);
  return m ? { element: m[1], length: m[2] === "" ? null : Number(m[2]) } : null;
}

export function randomValue(r, type, types) {
  const arr = splitArray(type);
  if (arr) {
    const n = arr.length ?? (r.chance(0.3) ? 0 : 1 + r.int(3));
    return Array.from({ length: n }, () => randomValue(r, arr.element, types));
  }
  if (types[type]) {
    const obj = {};
    for (const f of types[type]) obj[f.name] = randomValue(r, f.type, types);
    return obj;
  }
  if (type === "bool") return r.chance(0.5);
  if (type === "address") return randomAddress(r);
  if (type === "string") return randomString(r);
  if (type === "bytes") return ethers.hexlify(r.bytes(r.chance(0.2) ? 0 : r.int(70)));
  if (type.startsWith("bytes")) return ethers.hexlify(r.bytes(Number(type.slice(5))));
  return intJson(r, randomInt(r, type));
}

function withArrays(r, base) {
  if (!r.chance(0.35)) return base;
  let t = base;
  const dims = r.chance(0.25) ? 2 : 1;
  for (let d = 0; d < dims; d++) t += r.chance(0.5) ? "[]" : `[${1 + r.int(3)}]`;
  return t;
}

const DOMAIN_FIELDS = [["name", "string"], ["version", "string"], ["chainId", "uint256"],
                       ["verifyingContract", "address"], ["salt", "bytes32"]];

export function randomDomain(r) {
  const domain = {};
  const fields = [];
  for (const [name, type] of DOMAIN_FIELDS) {
    if (!r.chance(0.7)) continue;
    fields.push({ name, type });
    if (name === "chainId") domain[name] = intJson(r, BigInt(1 + r.int(100000)));
    else domain[name] = randomValue(r, type, {});
  }
  return { domain, fields };
}

function fieldName(r, used) {
  for (;;) {
    const n = r.pick(["amount", "who", "data", "note", "x", "y", "flag", "items", "_p", "valueA", "b", "nested"]) +
              (r.chance(0.5) ? String(r.int(100)) : "");
    if (!used.has(n)) return used.add(n), n;
  }
}

/** Random struct DAG: struct 0 is primary; each later struct is referenced by an earlier one. */
function randomTypes(r) {
  const count = 1 + r.int(4);
  const names = [];
  while (names.length < count) {
    const n = r.pick(NAME_POOL) + (r.chance(0.5) ? String(r.int(10)) : "");
    if (!names.includes(n)) names.push(n);
  }
  const types = {};
  const used = names.map(() => new Set());
  for (let i = 0; i < count; i++) {
    types[names[i]] = [];
    const nf = 1 + r.int(6);
    for (let k = 0; k < nf; k++)
      types[names[i]].push({ name: fieldName(r, used[i]), type: withArrays(r, r.pick(ATOMIC)) });
  }
  for (let j = 1; j < count; j++) {
    const parent = r.int(j);
    types[names[parent]].splice(r.int(types[names[parent]].length + 1), 0,
                                { name: fieldName(r, used[parent]), type: withArrays(r, names[j]) });
    if (r.chance(0.3) && j + 1 < count) {  // a second reference to a later struct
      const later = j + 1 + r.int(count - j - 1);
      types[names[j]].push({ name: fieldName(r, used[j]), type: withArrays(r, names[later]) });
    }
  }
  return { types, primaryType: names[0] };
}

/** One struct holding every size of one family (uint*, int* or bytes*), so every size is covered. */
function familyDoc(r, family) {
  const fields = ATOMIC.filter((t) => t.match(new RegExp(`^${family}\\d+$`))).map((t, i) => ({ name: `f${i}`, type: t }));
  return { types: { [`All_${family}`]: fields }, primaryType: `All_${family}` };
}

export function randomDocument(r, index) {
  const shape = index < 6 ? familyDoc(r, ["uint", "int", "bytes"][index % 3]) : randomTypes(r);
  const { domain, fields } = randomDomain(r);
  const types = { ...shape.types };
  const includeDomainType = r.chance(0.7);  // otherwise hanctl derives EIP712Domain from the domain's keys
  const doc = {
    types: includeDomainType ? { EIP712Domain: fields, ...types } : types,
    primaryType: shape.primaryType,
    domain,
    message: randomValue(r, shape.primaryType, types),
  };
  return { doc, domainFields: fields };
}
