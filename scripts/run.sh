#!/usr/bin/env bash
# The README's run command: set up, build, then run the gateway's main job on the embedded defaults.
# Until the HTTP gateway exists this runs the demo: sign an attestation with a development key and verify it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/gateway/hanctl --help
./build/gateway/hanctl demo --data-dir var
