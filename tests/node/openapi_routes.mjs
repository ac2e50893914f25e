// docs/openapi.yaml held to the server's route table (`http_route_table`: every route Core registers):
// the same (method, path) pairs both ways (HEAD is GET's), each path parameter declared, `security` on
// exactly the routes that need a key, and on each operation the refusals its route can give: 401/403
// with a key, 429 rate-limited, 429/503 on the validator pool, 400/413 with a body. No server is started.
//   node tests/node/openapi_routes.mjs HTTP_ROUTE_TABLE [OPENAPI_YAML]
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import yaml from "js-yaml";  // in node_modules with the reference packages (hardhat's mocha needs it)
import { ROOT, check, finish } from "./gateway_fixture.mjs";

const table = JSON.parse(execFileSync(process.argv[2]).toString());
const doc = yaml.load(fs.readFileSync(process.argv[3] ?? path.join(ROOT, "docs/openapi.yaml"), "utf8"));
const METHODS = ["get", "put", "post", "delete", "patch", "head", "options", "trace"];

const served = new Map(table.map((r) => [`${r.method} ${r.path}`, r]));
const documented = new Map();
for (const [p, item] of Object.entries(doc.paths ?? {})) {
  for (const m of METHODS) if (item[m]) documented.set(`${m.toUpperCase()} ${p}`, { path: p, item, op: item[m] });
}
check(table.length > 0, "the route table lists routes");

for (const key of served.keys()) check(documented.has(key), `${key} is served but not in docs/openapi.yaml`);
for (const [key, { path: p }] of documented) {
  // HEAD is served by the path's GET route (router.h), so a documented HEAD needs that GET.
  const route = key.startsWith("HEAD ") ? `GET ${p}` : key;
  check(served.has(route), `${key} is in docs/openapi.yaml but the server has no such route`);
}

for (const [key, route] of served) {
  const d = documented.get(key);
  if (!d) continue;
  const { item, op } = d;
  const codes = new Set(Object.keys(op.responses ?? {}));
  const needs = (code, why) => check(codes.has(code), `${key}: responses lack ${code} (${why})`);
  const params = [...(item.parameters ?? []), ...(op.parameters ?? [])];
  for (const [, name] of route.path.matchAll(/\{([^}]+)\}/g)) {
    check(params.some((q) => q.in === "path" && q.name === name && q.required), `${key}: path parameter ${name} is not declared (in: path, required)`);
  }
  const secured = Array.isArray(op.security) && op.security.length > 0;
  check(secured === route.roles.length > 0,
        `${key}: security ${secured ? "documented" : "absent"}, the route needs ${route.roles.length ? route.roles.join(" or ") : "no key"}`);
  if (route.roles.length) {
    needs("401", "no or an unknown key");
    needs("403", `a key without the role ${route.roles.join(" or ")}`);
    check((op.description ?? "").includes("role " + route.roles[0]), `${key}: the description names the role (role ${route.roles[0]})`);
  }
  if (route.roles.length && route.rateLimited) needs("429", "the key's rate limit");
  if (route.pooled) {
    needs("429", "client_queue_full: the key's share of the validator pool");
    needs("503", "queue_full, shutting_down: the validator pool");
  }
  if (op.requestBody) {
    needs("400", "a body that is not the JSON it takes");
    needs("413", "body_too_large");
  }
  for (const [code, r] of Object.entries(op.responses ?? {})) {
    check(/^[1-5]\d\d$/.test(code), `${key}: response ${code} is not a status code`);
    check(r.$ref || typeof r.description === "string", `${key} ${code}: a response needs a description`);
  }
}
console.log(`${served.size} routes, ${documented.size} documented operations`);
finish("openapi_routes");
