#!/usr/bin/env bash
# The robot in the map from ROS 1, end to end (tests/ros/CMakeLists.txt, ros.robot_link*):
# roscore on a free port; scripts/ros/moving_robot_publisher.py driving a robot on tf2
# (map -> odom -> base_link -> tool0, logged to OUT/published.csv); scripts/ros/view_listener.py
# logging the view handloco publishes (OUT/views.csv); `handloco xr --headless --robot ros`
# against the replay runtime, paced in real time over an 8 s synthesized session, with map.axes
# z_up and robot.tool_frame tool0 (OUT/robot.config.json); then check_robot_poses.py compares the
# three (the robot on every row as published, every view as received) and this script checks
# what the app said. Everything it starts is stopped on exit (scripts/ros/roscore_session.sh).
#   check_robot_link.sh --handloco BIN --model MODEL --out OUT [--stall-after S --stall-for T]
# --stall-after/--stall-for: the publisher stalls (publishes nothing) for T s after S s; the app
# must keep going, the rows during the stall stale, the link's messages not repeated.
# Prints the figures (check_robot_poses.py's, the app's frame work and robot summary).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
scripts=$(cd "$here/../../scripts/ros" && pwd)
ROS_SESSION_NAME=check_robot_link
source "$scripts/roscore_session.sh"
fail() { ros_die "$@"; }

handloco="" model="" out="" stall_after="" stall_for=""
while (($#)); do
  case "$1" in
    --handloco) handloco=$2; shift 2 ;;
    --model) model=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --stall-after) stall_after=$2; shift 2 ;;
    --stall-for) stall_for=$2; shift 2 ;;
    *) fail "unknown option '$1'" ;;
  esac
done
[[ -n "$handloco" && -n "$model" && -n "$out" ]] || fail "needs --handloco, --model and --out"
[[ ( -z "$stall_after" && -z "$stall_for" ) || ( -n "$stall_after" && -n "$stall_for" ) ]] ||
  fail "--stall-after and --stall-for go together"
build=$(cd "$(dirname "$handloco")/.." && pwd)
runtime=$build/xr/replay_runtime/handloco_replay_runtime.json
[[ -f "$runtime" ]] || fail "no replay runtime at $runtime"

rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)
"$handloco" synth --sequence 8 --seed 5 --out "$out/session.capture.csv" >/dev/null
cat >"$out/robot.config.json" <<'JSON'
{
  "format": "handloco-config/1",
  "map": {"axes": "z_up"},
  "robot": {"tool_frame": "tool0"}
}
JSON

ros_session_start "$out" 150
logs=$ros_logs

# The listener first, so that it is subscribed before the app advertises (the app waits for
# subscribers registered at its start, and then misses no view).
ros_start "$logs/view_listener.log" "$ros_python" "$scripts/view_listener.py" --log "$out/views.csv" \
  --ready "$out/listener.ready"
pid_listener=$ros_pid
listener_ready() {
  ros_running "$pid_listener" || fail "view_listener exited; its log: $logs/view_listener.log"
  [[ -e "$out/listener.ready" ]]
}
ros_wait_for 30 "view_listener's subscriptions (log: $logs/view_listener.log)" listener_ready

stall=()
[[ -n "$stall_after" ]] && stall=(--stall-after "$stall_after" --stall-for "$stall_for")
ros_start "$logs/publisher.log" "$ros_python" "$scripts/moving_robot_publisher.py" --log "$out/published.csv" \
  --rate 50 "${stall[@]}"
pid_publisher=$ros_pid
publishing() {  # the header and a few ticks
  ros_running "$pid_publisher" || fail "moving_robot_publisher exited; its log: $logs/publisher.log"
  [[ -f "$out/published.csv" ]] && (($(wc -l <"$out/published.csv") > 5))
}
ros_wait_for 30 "the publisher's first ticks (log: $logs/publisher.log)" publishing

echo "check_robot_link: running handloco xr --robot ros (${stall[*]:-no stall})"
start=$SECONDS
status=0
XR_RUNTIME_JSON=$runtime HANDLOCO_REPLAY_CAPTURE=$out/session.capture.csv HANDLOCO_REPLAY_PACE=realtime \
  timeout --kill-after=5 120 "$handloco" xr --headless --model "$model" --out "$out/xr" --robot ros \
  --config "$out/robot.config.json" >"$out/xr.stdout" 2>"$out/xr.stderr" </dev/null || status=$?
echo "check_robot_link: handloco xr took $((SECONDS - start)) s (exit $status)"
((status == 0)) || { tail -n 20 "$out/xr.stderr" >&2; fail "handloco xr failed (exit $status); $out/xr.stderr"; }
[[ -f "$out/xr/trajectory.csv" ]] || fail "no $out/xr/trajectory.csv"

# Every view is out when the app ends (it lingers); the listener logs them: wait until its log
# holds one per row or stops growing for 2 s.
rows=$(($(wc -l <"$out/xr/trajectory.csv") - 1))
last=-1 still=0
for ((i = 0; i < 150 && still < 20; i++)); do
  n=$(($(wc -l <"$out/views.csv") - 1))
  ((n >= rows)) && break
  if ((n == last)); then still=$((still + 1)); else still=0; last=$n; fi
  sleep 0.1
done
ros_stop "$pid_listener" TERM
ros_stop "$pid_publisher" TERM
cat "$logs/publisher.log" "$logs/view_listener.log"

check=()
[[ -n "$stall_for" ]] && check=(--stall "$stall_for")
"$ros_python" "$here/check_robot_poses.py" --trajectory "$out/xr/trajectory.csv" --published "$out/published.csv" \
  --views "$out/views.csv" --axes z_up --stale-ms 500 "${check[@]}" || fail "the poses do not match (above)"

# What the app said about the robot: each kind of line at most once (once per absence, once
# when stale), and nothing of the kind at all without a stall.
mapfile -t said < <(grep '^robot:' "$out/xr.stderr" || true)
for line in "${said[@]}"; do echo "check_robot_link: the app said: $line"; done
absent=$(grep -c '^robot: no transform' "$out/xr.stderr" || true)
stale=$(grep -ci '^robot:.*stale' "$out/xr.stderr" || true)
((absent <= 1)) || fail "the app said 'robot: no transform' $absent times ($out/xr.stderr)"
((stale <= 1)) || fail "the app said the robot is stale $stale times ($out/xr.stderr)"

# The figures for the notes: the app's frame work and the link's costs, as it reports them.
grep -h 'frame work' "$out/xr.stdout" "$out/xr.stderr" | sed 's/^/check_robot_link: /' || true
"$ros_python" - "$out/xr/summary.json" <<'PY' || true
import json, sys
summary = json.load(open(sys.argv[1]))
def walk(value, path):
    if isinstance(value, dict):
        for key, item in value.items():
            walk(item, path + [key])
    elif isinstance(value, (int, float)) and ("robot" in path or any("frame" in p and "ms" in p for p in path)):
        print(f"check_robot_link: summary {'.'.join(path)} = {value}")
walk(summary, [])
PY
# With a stall: the same session without --robot, for today's worst frame (the app's work from
# xrBeginFrame to xrEndFrame). No frame of the stalled run may wait on ROS: its worst frame may
# not pass that one by more than 50 ms (a lookup that blocked would take the stall's 3 s; the
# margin is the scheduling noise of a busy 2-core machine, not an allowance for the link).
if [[ -n "$stall_for" ]]; then
  XR_RUNTIME_JSON=$runtime HANDLOCO_REPLAY_CAPTURE=$out/session.capture.csv HANDLOCO_REPLAY_PACE=realtime \
    timeout --kill-after=5 120 "$handloco" xr --headless --model "$model" --out "$out/xr-no-robot" \
    --config "$out/robot.config.json" >"$out/xr-no-robot.stdout" 2>"$out/xr-no-robot.stderr" </dev/null ||
    fail "handloco xr without --robot failed; $out/xr-no-robot.stderr"
  "$ros_python" - "$out/xr/summary.json" "$out/xr-no-robot/summary.json" <<'PY' || fail "a frame waited on the stalled publisher (above)"
import json, sys
stalled = json.load(open(sys.argv[1]))["frame_work_ms"]
today = json.load(open(sys.argv[2]))["frame_work_ms"]
print(f"check_robot_link: worst frame with the stalled publisher {stalled['worst']:.3f} ms (median {stalled['median']:.4f}); "
      f"without --robot {today['worst']:.3f} ms (median {today['median']:.4f})")
sys.exit(0 if stalled["worst"] <= today["worst"] + 50.0 else 1)
PY
fi
echo "check_robot_link: passed"
