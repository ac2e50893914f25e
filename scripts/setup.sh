#!/usr/bin/env bash
# Installs everything the project needs on Debian 12 (as root): Debian packages, then the npm test tools.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(cmake g++ make pkg-config libsecp256k1-dev libssl-dev libboost-dev nlohmann-json3-dev libmujoco-dev
          libeigen3-dev libsqlite3-dev sqlite3 libcrypto++-dev libcli11-dev libspdlog-dev libgtest-dev
          libbenchmark-dev libtomlplusplus-dev libhnswlib-dev)
PACKAGES+=(prometheus-cpp-dev)  # the HTTP server's /metrics (Boost.Beast itself is in libboost-dev)
PACKAGES+=(libpqxx-dev postgresql)  # the registry's PostgreSQL backend and the server its tests start
PACKAGES+=(clang-14 libclang-rt-14-dev)  # the ASan stage and libFuzzer (scripts/sanitize.sh, scripts/fuzz.sh)
missing=()
for p in "${PACKAGES[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then missing+=(nodejs npm); fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}"
fi

if [ -f package-lock.json ]; then
  if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
    echo "setup: npm ci"
    npm ci --no-audit --no-fund --loglevel=error
  fi
fi
