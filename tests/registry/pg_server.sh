#!/usr/bin/env bash
# Starts (or stops) a throwaway PostgreSQL server for the tests: initdb in a temporary folder, Unix socket
# only, a free port; writes the connection URI of its database han_test to STATE_DIR/uri.
#   pg_server.sh start STATE_DIR    pg_server.sh stop STATE_DIR
# As root, the server runs as the `postgres` user (PostgreSQL refuses to run as root). Any failure to
# start exits non-zero: the tests that need the server then fail, they never skip.
set -euo pipefail
cmd=${1:?start|stop}
state=${2:?state dir}
mkdir -p "$state"

bindir=${HAN_PG_BINDIR:-$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1)}
[ -x "$bindir/initdb" ] || { echo "pg_server: no PostgreSQL server binaries (apt package postgresql)" >&2; exit 1; }
as_server() {
  if [ "$(id -u)" = 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi
}

stop() {
  [ -f "$state/dir" ] || return 0
  local dir; dir=$(cat "$state/dir")
  if [ -d "$dir/data" ]; then as_server "$bindir/pg_ctl" -D "$dir/data" -m immediate -w stop >/dev/null 2>&1 || true; fi
  rm -rf "$dir"
  rm -f "$state/dir" "$state/uri"
}

if [ "$cmd" = stop ]; then stop; exit 0; fi
[ "$cmd" = start ] || { echo "pg_server: unknown command $cmd" >&2; exit 2; }
stop  # a server left by an interrupted run

dir=$(mktemp -d /tmp/han_pg_XXXXXX)
echo "$dir" >"$state/dir"
chmod 755 "$dir"
[ "$(id -u)" = 0 ] && chown postgres: "$dir"
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')

as_server "$bindir/initdb" -D "$dir/data" -U postgres --auth=trust --locale=C -E UTF8 --no-sync >"$dir/initdb.log" 2>&1 ||
  { cat "$dir/initdb.log" >&2; exit 1; }
# The tests kill clients, never this server: fsync off only spares the shared disk (HAN_PG_FSYNC=on for benchmarks).
as_server "$bindir/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 60 \
  -o "-k $dir -p $port -c listen_addresses='' -c fsync=${HAN_PG_FSYNC:-off} -c max_connections=200" start >/dev/null ||
  { cat "$dir/server.log" >&2; exit 1; }
as_server "$bindir/psql" -q -h "$dir" -p "$port" -U postgres -d postgres -c "CREATE DATABASE han_test" ||
  { cat "$dir/server.log" >&2; exit 1; }
echo "postgresql:///han_test?host=$dir&port=$port&user=postgres" >"$state/uri"
echo "pg_server: PostgreSQL $("$bindir/postgres" --version | awk '{print $3}') at $dir port $port"
