#!/usr/bin/env bash
# The app's side of ros.live_map: `handloco xr --headless --cloud MAPS --watch` against the
# replay runtime built beside HANDLOCO, paced in real time over CAPTURE. The runtime's
# manifest is found from the program's own build folder, so the test's command line names
# no build path but the program and its own folder (structure.tests_own_their_outputs).
#   run_xr_watch.sh HANDLOCO MODEL CAPTURE OUT MAPS
set -euo pipefail
(($# == 5)) || { echo "usage: run_xr_watch.sh HANDLOCO MODEL CAPTURE OUT MAPS" >&2; exit 2; }
handloco=$1 model=$2 capture=$3 out=$4 maps=$5
build=$(cd "$(dirname "$handloco")/.." && pwd)
export XR_RUNTIME_JSON=$build/xr/replay_runtime/handloco_replay_runtime.json
export HANDLOCO_REPLAY_CAPTURE=$capture HANDLOCO_REPLAY_PACE=realtime
[[ -f "$XR_RUNTIME_JSON" ]] || { echo "run_xr_watch: no replay runtime at $XR_RUNTIME_JSON" >&2; exit 1; }
# exec: ros-live-map's SIGTERM reaches handloco itself, which ends the session and commits its outputs.
exec "$handloco" xr --headless --model "$model" --out "$out" --cloud "$maps" --watch
