# Sourced by bash scripts (tests/ros/check_robot_link.sh): a ROS 1 master of the script's own,
# as scripts/ros-live-map starts one. A free port (runs side by side and a user's roscore do
# not meet), ROS's files under the script's folder (not ~/.ros), every child in its own process
# group under a `timeout` (stopping it stops what it started; none outlives the limit even if
# the script is killed), all stopped, newest first, when the script exits.
#
#   source scripts/ros/roscore_session.sh
#   ros_session_start DIR [LIMIT_S]   exports ROS_MASTER_URI, ROS_HOSTNAME, ROS_HOME, ROS_LOG_DIR
#                                     (DIR/ros-home, DIR/logs/ros), starts roscore (log
#                                     DIR/logs/roscore.log), waits for the master (30 s); children
#                                     are killed LIMIT_S (default 170) seconds after their start
#   ros_start LOG CMD...              CMD in the background, its own group; its id in $ros_pid
#   ros_stop PID [SIGNAL]             SIGNAL (default INT) to its group, SIGKILL after 10 s
#   ros_session_stop                  every child, newest first (the EXIT trap)
#   ros_die MESSAGE                   says MESSAGE on stderr and exits 1 (the trap stops all)
# ROS_SESSION_NAME (default the script's name) prefixes the messages.

ros_python=/usr/bin/python3  # Debian's: rospy is there, not in a pyenv python3 on PATH
ros_session_pids=()
ros_session_limit=170

ros_die() { echo "${ROS_SESSION_NAME:-$(basename "$0")}: $*" >&2; exit 1; }
ros_running() { kill -0 "$1" 2>/dev/null; }

ros_start() {
  local log=$1; shift
  setsid timeout --kill-after=5 "$ros_session_limit" "$@" </dev/null >"$log" 2>&1 &
  ros_pid=$!
  ros_session_pids+=("$ros_pid")
}

ros_stop() {
  local pid=$1 signal=${2:-INT} i
  ros_running "$pid" || return 0
  kill "-$signal" -- "-$pid" 2>/dev/null || true
  for ((i = 0; i < 100; i++)); do ros_running "$pid" || return 0; sleep 0.1; done
  echo "${ROS_SESSION_NAME:-$(basename "$0")}: process group $pid ignored SIG$signal for 10 s; killing it" >&2
  kill -KILL -- "-$pid" 2>/dev/null || true
}

ros_session_stop() {
  local i
  for ((i = ${#ros_session_pids[@]} - 1; i >= 0; i--)); do ros_stop "${ros_session_pids[i]}"; done
  wait 2>/dev/null || true
}

ros_wait_for() {  # ros_wait_for SECONDS WHAT CMD...: polls CMD until it succeeds, or dies saying WHAT
  local seconds=$1 what=$2 deadline=$((SECONDS + $1)); shift 2
  until "$@"; do
    ((SECONDS < deadline)) || ros_die "timed out after $seconds s waiting for $what"
    sleep 0.2
  done
}

ros_master_online() {
  ros_running "$ros_roscore_pid" || ros_die "roscore exited; its log: $ros_logs/roscore.log"
  timeout 5 "$ros_python" -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' 2>/dev/null
}

ros_session_start() {
  local dir=$1 port
  ros_session_limit=${2:-170}
  command -v roscore >/dev/null || ros_die "roscore not found: install Debian's ROS with scripts/setup --ros"
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  ros_logs=$dir/logs
  rm -rf "$dir/ros-home" "$ros_logs/ros"
  mkdir -p "$ros_logs"
  port=$("$ros_python" -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI=http://localhost:$port ROS_HOSTNAME=localhost
  export ROS_HOME=$dir/ros-home ROS_LOG_DIR=$ros_logs/ros
  unset ROS_IP
  trap ros_session_stop EXIT
  trap 'echo "${ROS_SESSION_NAME:-$(basename "$0")}: interrupted; stopping everything" >&2; exit 130' INT TERM
  ros_start "$ros_logs/roscore.log" roscore -p "$port"
  ros_roscore_pid=$ros_pid
  ros_wait_for 30 "the ROS master on port $port (log: $ros_logs/roscore.log)" ros_master_online
}
