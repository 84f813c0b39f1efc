#!/usr/bin/env bash
# The ROS 1 live map end to end (tests/ros/CMakeLists.txt): runs scripts/ros-live-map into
# OUT/live with a coloured map (x y z rgb, RTAB-Map's layout) and checks that it wrote COUNT
# PCDs that handloco's own loader reads, message k (in stamp order) holding k * PER_STEP points. With a command after `--` (the --watch hook),
# ros-live-map runs it while the map grows and its log must show the swaps to growing maps.
#   check_live_map.sh --handloco BIN --script ros-live-map --out OUT --count N --points-per-step P
#                     [--stop-after S] [-- COMMAND...]     (--stop-after: ros-live-map's, for `xr --watch`)
#   check_live_map.sh --handloco BIN --check MAPS --count N --points-per-step P   (only the checks, on MAPS)
# OUT/session.capture.csv: a synthesized capture for COMMAND to replay (written before it runs).
set -euo pipefail
fail() { echo "check_live_map: $*" >&2; exit 1; }

handloco="" script="" out="" maps="" count="" per_step="" stop_after=()
while (($#)); do
  case "$1" in
    --stop-after) stop_after=(--stop-after "$2"); shift 2 ;;
    --handloco) handloco=$2; shift 2 ;;
    --script) script=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --check) maps=$2; shift 2 ;;
    --count) count=$2; shift 2 ;;
    --points-per-step) per_step=$2; shift 2 ;;
    --) shift; break ;;
    *) fail "unknown option '$1'" ;;
  esac
done
[[ -n "$handloco" && -n "$count" && -n "$per_step" && ( -n "$maps" || ( -n "$script" && -n "$out" ) ) ]] ||
  fail "needs --handloco, --count, --points-per-step and either --check MAPS or --script and --out"

if [[ -z "$maps" ]]; then
  rm -rf "$out"
  mkdir -p "$out"
  # Long enough for a real-time-paced `xr --watch` to outlast the map's growth (it is stopped after it).
  "$handloco" synth --sequence 60 --seed 5 --out "$out/session.capture.csv" >/dev/null
  start=$SECONDS
  "$script" --out "$out/live" --count "$count" --points-per-step "$per_step" --rgb "${stop_after[@]}" ${1:+--} "$@" ||
    fail "ros-live-map failed (exit $?)"
  echo "check_live_map: ros-live-map took $((SECONDS - start)) s"
  maps=$out/live/maps
fi

# pointcloud_to_pcd names a file by its message's stamp in microseconds: names of one
# length sort as the messages were published.
files=("$maps"/*.pcd)
[[ -e "${files[0]}" ]] || fail "no PCD in $maps"
((${#files[@]} == count)) || fail "expected $count PCDs in $maps, found ${#files[@]}"
k=0
for file in "${files[@]}"; do
  k=$((k + 1))
  info=$("$handloco" cloud info "$file") || fail "handloco cloud info $file failed"
  points=$(sed -n 's/^loaded points: //p' <<<"$info")
  fields=$(sed -n 's/^fields: //p' <<<"$info")
  [[ "$fields" == "x y z _ rgb" ]] || fail "$(basename "$file"): fields '$fields', expected PCL's x y z _ rgb"
  ((points == k * per_step)) || fail "$(basename "$file") (message $k): $points points, expected $((k * per_step))"
  echo "check_live_map: $(basename "$file"): $points points"
done

# The --watch hook: each swap prints `cloud: N points from FILE (load X ms, upload Y ms)`.
# The swaps must go to ever larger maps of this run, the last to the full map.
if (($#)); then
  log=$out/live/logs/command.log
  mapfile -t swaps < <(sed -n 's/^cloud: \([0-9]*\) points from .*/\1/p' "$log")
  ((${#swaps[@]} > 0)) || fail "the command printed no 'cloud: N points from FILE' line ($log)"
  previous=0
  for points in "${swaps[@]}"; do
    ((points > previous && points % per_step == 0)) || fail "swap to $points points after $previous ($log)"
    previous=$points
  done
  ((previous == count * per_step)) || fail "the last swap was to $previous points, not the full $((count * per_step)) ($log)"
  echo "check_live_map: the command swapped maps ${#swaps[@]} times, up to $previous points"
fi
