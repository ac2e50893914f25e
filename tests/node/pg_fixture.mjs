// The PostgreSQL side of the multi-instance tests: the server that CTest's registry_pg fixture started
// (tests/registry/pg_server.sh writes its URI to $HAN_PG_STATE_DIR/uri), a fresh schema per test on it, and
// queries through psql, so the test reads the database without the project's code.
import { execFileSync } from "node:child_process";
import fs from "node:fs";

function psqlPath() {
  const bins = fs.existsSync("/usr/lib/postgresql") ? fs.readdirSync("/usr/lib/postgresql").sort() : [];
  for (const v of bins.reverse()) if (fs.existsSync(`/usr/lib/postgresql/${v}/bin/psql`)) return `/usr/lib/postgresql/${v}/bin/psql`;
  return "psql";
}
const PSQL = psqlPath();

/// One SQL statement's rows, each an array of text fields.
export function pgQuery(uri, sql) {
  const out = execFileSync(PSQL, ["-X", "-q", "-A", "-t", "-F", "\t", "-v", "ON_ERROR_STOP=1", "-c", sql, uri],
                           { stdio: ["ignore", "pipe", "pipe"] }).toString();
  return out.split("\n").filter((l) => l.length > 0).map((l) => l.split("\t"));
}
export const pgScalar = (uri, sql) => pgQuery(uri, sql)[0]?.[0];

/// A new, empty schema on the test server: {uri (its search_path set), drop()}. Fails (throws) when the
/// server is not there: the test fails, it never skips.
export function pgFreshSchema(prefix) {
  const state = process.env.HAN_PG_STATE_DIR;
  if (!state || !fs.existsSync(`${state}/uri`)) throw new Error("HAN_PG_STATE_DIR holds no test server URI (did registry_pg_start run?)");
  const server = fs.readFileSync(`${state}/uri`, "utf8").trim();
  const schema = `${prefix}_${process.pid}_${Date.now() % 100000}`;
  pgQuery(server, `CREATE SCHEMA ${schema}`);
  return { uri: `${server}&options=-csearch_path%3D${schema}`, drop: () => pgQuery(server, `DROP SCHEMA ${schema} CASCADE`) };
}
