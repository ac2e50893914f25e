#!/usr/bin/env bash
# Issue 10's numbers in one run: bench_registry (appends/s, then 1–3 concurrent writers) on SQLite and on
# PostgreSQL, then bench_gateway (episodes/s through HTTP) on one SQLite instance and on 1, 2 and 3
# instances sharing one PostgreSQL database. The server is a throwaway PostgreSQL from
# tests/registry/pg_server.sh with fsync ON (durable commits, as SQLite's synchronous=FULL); every benchmark
# runs under nice -n 10 (the machine may be shared: the load average is printed before and after).
#   bench/bench_postgres.sh [LEAVES=5000] [EPISODES=24] [FRAMES=90] [WORKERS=cores]
set -euo pipefail
cd "$(dirname "$0")/.."
bench=${BUILD_DIR:-build}/bench
leaves=${1:-5000} episodes=${2:-24} frames=${3:-90} workers=${4:-$(nproc)}
state=$(mktemp -d /tmp/han_bench_pg_XXXXXX)
trap 'tests/registry/pg_server.sh stop "$state"; rm -rf "$state"' EXIT
HAN_PG_FSYNC=on tests/registry/pg_server.sh start "$state"
uri=$(cat "$state/uri")
# A fresh database per run (the benchmarks need an empty one): the server URI with another database name.
fresh() {
  psql -X -q -v ON_ERROR_STOP=1 "$uri" -c "CREATE DATABASE $1" >&2
  echo "${uri/\/han_test\?//$1?}"
}
run() { echo "\$ $*" | sed -E 's/postgresql:[^ ]*/postgresql:…/'; nice -n 10 "$@"; }

echo "machine: $(nproc) cores; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
run "$bench/bench_registry" "$leaves" --writers 3
run "$bench/bench_registry" "$leaves" --writers 3 --db "$(fresh bench_registry)"
run "$bench/bench_gateway" "$episodes" "$workers" "$frames"
for k in 1 2 3; do
  run "$bench/bench_gateway" "$episodes" "$workers" "$frames" --db "$(fresh bench_gateway_$k)" --instances "$k"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
