#!/usr/bin/env bash
# The 10-minute soak (issue 9; not in CI; results in docs/soak.md): `hanctl serve` from build/ under mixed
# traffic at and beyond its capacity (scripts/soak.mjs says what is sent and what fails the run).
#   bash scripts/soak.sh [SECONDS]      default 600; needs build/gateway/hanctl and node_modules (setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
hanctl=build/gateway/hanctl
[ -x "$hanctl" ] || { echo "soak: $hanctl is missing (bash scripts/build.sh)" >&2; exit 2; }
exec node scripts/soak.mjs "$hanctl" "$seconds"
