#!/usr/bin/python3
"""Publishes a robot driving a known path on tf2, as a mobile manipulator's stack does.

  map -> odom          static (/tf_static): a fixed offset and yaw
  odom -> base_link    at --rate Hz: a circle of radius 2 m at 0.3 m/s, yaw along the tangent (z up)
  base_link -> tool0   at --rate Hz: an arm-like offset, about 0.5 m ahead and 0.4 m up, nodding

The two moving transforms of one tick share one stamp (ros Time.now()) and go out in one
/tf message. Every tick is logged to --log as the COMPOSED map -> base_link and
map -> tool0 poses (pure-Python quaternion algebra on the very floats published, full
double precision, repr()):

  stamp_ns,base_x,base_y,base_z,base_qx,base_qy,base_qz,base_qw,tool_x,tool_y,tool_z,tool_qx,tool_qy,tool_qz,tool_qw

--stall-after S --stall-for T: after S seconds of publishing, nothing moving is published
for T seconds (a stalled stack; tf2 keeps the last transform), then it goes on.
Runs under Debian's /usr/bin/python3 (rospy, tf2_ros). Exits cleanly, log flushed, on
SIGTERM or SIGINT, or after --duration seconds (0: until signalled).

  moving_robot_publisher.py --log CSV [--rate 50] [--duration 0] [--stall-after S --stall-for T]
                            [--map map] [--odom odom] [--base base_link] [--tool tool0] [--no-tool]
"""
import argparse
import math
import signal
import sys
import time

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped

RADIUS_M = 2.0
SPEED_M_S = 0.3
MAP_FROM_ODOM = ((1.5, -0.7, 0.05), 0.4)  # translation, yaw (rad)

HEADER = ("stamp_ns,base_x,base_y,base_z,base_qx,base_qy,base_qz,base_qw,"
          "tool_x,tool_y,tool_z,tool_qx,tool_qy,tool_qz,tool_qw")


# Quaternions are (x, y, z, w) tuples, Hamilton products, as tf2's.
def q_mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


def q_rotate(q, v):
    x, y, z, w = q
    vx, vy, vz = v
    # v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    cx, cy, cz = y * vz - z * vy, z * vx - x * vz, x * vy - y * vx
    ccx, ccy, ccz = y * cz - z * cy, z * cx - x * cz, x * cy - y * cx
    return (vx + 2.0 * (w * cx + ccx), vy + 2.0 * (w * cy + ccy), vz + 2.0 * (w * cz + ccz))


def compose(a, b):
    """parent-from-child a times child-from-grandchild b: (translation, rotation)."""
    (pa, qa), (pb, qb) = a, b
    r = q_rotate(qa, pb)
    return ((pa[0] + r[0], pa[1] + r[1], pa[2] + r[2]), q_mul(qa, qb))


def q_axis(axis, angle):
    s = math.sin(0.5 * angle)
    return (s * axis[0], s * axis[1], s * axis[2], math.cos(0.5 * angle))


def yaw(angle):
    return q_axis((0.0, 0.0, 1.0), angle)


def odom_from_base(t):
    """The circle: anticlockwise from (R, 0) at SPEED, heading (+X) along the tangent."""
    theta = SPEED_M_S / RADIUS_M * t
    return ((RADIUS_M * math.cos(theta), RADIUS_M * math.sin(theta), 0.0), yaw(theta + 0.5 * math.pi))


def base_from_tool(t):
    """The arm: about 0.5 m ahead and 0.4 m up, swaying a little, the tool nodding about y."""
    two_pi = 2.0 * math.pi
    p = (0.5 + 0.05 * math.sin(two_pi * 0.3 * t), 0.05 * math.sin(two_pi * 0.2 * t),
         0.4 + 0.03 * math.sin(two_pi * 0.5 * t))
    q = q_mul(yaw(0.2 * math.sin(two_pi * 0.1 * t)), q_axis((0.0, 1.0, 0.0), 0.35 * math.sin(two_pi * 0.25 * t)))
    return (p, q)


def transform_msg(stamp, parent, child, pose):
    (p, q) = pose
    m = TransformStamped()
    m.header.stamp = stamp
    m.header.frame_id = parent
    m.child_frame_id = child
    m.transform.translation.x, m.transform.translation.y, m.transform.translation.z = p
    m.transform.rotation.x, m.transform.rotation.y, m.transform.rotation.z, m.transform.rotation.w = q
    return m


def fields(pose):
    (p, q) = pose
    return [repr(v) for v in p + q]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--log", required=True, help="CSV of every tick's composed poses")
    parser.add_argument("--rate", type=float, default=50.0, help="ticks per second")
    parser.add_argument("--duration", type=float, default=0.0, help="seconds, 0: until SIGTERM/SIGINT")
    parser.add_argument("--stall-after", type=float, default=None, help="seconds of publishing before the stall")
    parser.add_argument("--stall-for", type=float, default=0.0, help="seconds without a moving transform")
    parser.add_argument("--map", default="map")
    parser.add_argument("--odom", default="odom")
    parser.add_argument("--base", default="base_link")
    parser.add_argument("--tool", default="tool0")
    parser.add_argument("--no-tool", action="store_true", help="publish no tool frame")
    args = parser.parse_args(rospy.myargv()[1:])
    if args.rate <= 0:
        sys.exit("moving_robot_publisher: --rate must be > 0")

    stop = []
    rospy.init_node("moving_robot_publisher", anonymous=True, disable_signals=True)
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.append(True))

    static = tf2_ros.StaticTransformBroadcaster()
    map_from_odom = (MAP_FROM_ODOM[0], yaw(MAP_FROM_ODOM[1]))
    static.sendTransform(transform_msg(rospy.Time.now(), args.map, args.odom, map_from_odom))
    broadcaster = tf2_ros.TransformBroadcaster()

    period = 1.0 / args.rate
    start = rospy.get_time()
    ticks = stalled_ticks = 0
    with open(args.log, "w", buffering=1) as log:  # line-buffered: every tick is in the file at once
        log.write(HEADER + "\n")
        next_tick = start
        while not stop and not rospy.is_shutdown():
            now = rospy.Time.now()
            t = now.to_sec() - start
            if args.duration > 0 and t >= args.duration:
                break
            stalled = args.stall_after is not None and args.stall_after <= t < args.stall_after + args.stall_for
            if stalled:
                stalled_ticks += 1
            else:
                base = odom_from_base(t)
                messages = [transform_msg(now, args.odom, args.base, base)]
                map_base = compose(map_from_odom, base)
                row = [str(now.to_nsec())] + fields(map_base)
                if not args.no_tool:
                    tool = base_from_tool(t)
                    messages.append(transform_msg(now, args.base, args.tool, tool))
                    row += fields(compose(map_base, tool))
                else:
                    row += [""] * 7
                broadcaster.sendTransform(messages)
                log.write(",".join(row) + "\n")
                ticks += 1
            next_tick += period
            delay = next_tick - rospy.get_time()
            if delay > 0:
                time.sleep(delay)  # wall time: this robot runs on the wall clock (no /clock)
            else:
                next_tick = rospy.get_time()
    print(f"moving_robot_publisher: {ticks} ticks published, {stalled_ticks} stalled, log {args.log}", flush=True)
    rospy.signal_shutdown("done")


if __name__ == "__main__":
    main()
