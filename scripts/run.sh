#!/usr/bin/env bash
# The README's run command: set up, build, then start the HTTP gateway on its embedded defaults
# (data in var/, config/gateway.toml, a development oracle keystore made on first run) and print a
# ready-to-paste curl flow with real signatures (examples/submit_episode.mjs signs with ethers).
# HAN_LISTEN=HOST:PORT overrides the address (default 127.0.0.1:8740), HAN_RUN_DATA the data folder
# (default var/). Ctrl-C or SIGTERM stops it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
HANCTL=./build/gateway/hanctl
DATA=${HAN_RUN_DATA:-var}
LISTEN=${HAN_LISTEN:-127.0.0.1:8740}
mkdir -p "$DATA/example"
# Keys for the flow: made once, kept (mode 0600) next to the data so a rerun prints the same flow.
for role in ingest admin; do
  if [ ! -s "$DATA/example/$role.key" ]; then
    (umask 077; "$HANCTL" apikey create --data-dir "$DATA" --role "$role" >"$DATA/example/$role.key")
  fi
done

"$HANCTL" serve --data-dir "$DATA" --listen "$LISTEN" >"$DATA/example/serve.out" &
SERVER=$!
trap 'kill -TERM $SERVER 2>/dev/null || true; wait $SERVER' INT TERM
for _ in $(seq 1 600); do
  grep -q '^listening on ' "$DATA/example/serve.out" 2>/dev/null && break
  kill -0 $SERVER 2>/dev/null || { echo "run.sh: the gateway did not start" >&2; exit 1; }
  sleep 0.1
done
cat "$DATA/example/serve.out"
URL=$(sed -n 's/^listening on //p' "$DATA/example/serve.out")
# A fresh contributor and device each run, and the bundled walk moved to a random spot of the floor (a new
# episodeHash): the same file again would be the same episode, answered 200 with the first run's attestation.
node examples/submit_episode.mjs --url "$URL" --write-bodies "$DATA/example" --fresh-copy 1 >/dev/null

cat <<FLOW

# --- the gateway is running; paste these in another shell (from $(pwd)) ---
INGEST=\$(cat $DATA/example/ingest.key) ADMIN=\$(cat $DATA/example/admin.key)
curl -s $URL/healthz; echo
# bind the capture device to the contributor (DeviceBinding signed by the contributor)
curl -s -X POST $URL/v1/devices -H "Authorization: Bearer \$INGEST" -H 'Content-Type: application/json' -d @$DATA/example/binding.json; echo
# submit the bundled walk (EpisodeSubmission signed by the device); the gate runs, the oracle signs
curl -s -X POST $URL/v1/episodes -H "Authorization: Bearer \$INGEST" -H 'Content-Type: application/json' -d @$DATA/example/episode.json | head -c 600; echo
# sign a checkpoint now, read it, and the attestation with its inclusion proof against it
curl -s -X POST $URL/v1/log/checkpoint -H "Authorization: Bearer \$ADMIN"; echo
curl -s $URL/v1/attestations/$(node -e "console.log(require('./$DATA/example/episode.json').episodeHash)"); echo
curl -s $URL/v1/validator | head -c 300; echo
curl -s $URL/metrics | grep ^han_ | head -20
# or the whole flow, verified with ethers: node examples/submit_episode.mjs --url $URL --key \$INGEST
FLOW
wait $SERVER
