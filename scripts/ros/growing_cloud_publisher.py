#!/usr/bin/python3
"""Publishes a PointCloud2 map that grows, as RTAB-Map's assembled map does while a robot explores.

Message k (1..count) holds k * points-per-step points: a floor, then walls appearing one
shelf at a time, each step adding the same number of points, so a reader of the written
files can tell from a file's point count which message it holds. Float32 x, y, z; frame_id
`map`. Runs under Debian's /usr/bin/python3 (rospy and sensor_msgs live there, not in a pyenv).

With --rgb also a packed colour per point, at offset 16 as in PCL's PointXYZRGB (RTAB-Map's map).

  growing_cloud_publisher.py [--topic /rtabmap/cloud_map] [--count 5] [--points-per-step 2000] [--rate 2] [--rgb]
"""
import argparse
import math
import signal
import struct
import sys

import rospy
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2, PointField
from std_msgs.msg import Header

XYZ = [PointField(name, offset, PointField.FLOAT32, 1)
       for name, offset in (("x", 0), ("y", 4), ("z", 8))]
# PCL packs r, g, b into the bytes of one float (its PointXYZRGB, what RTAB-Map publishes).
XYZRGB = XYZ + [PointField("rgb", 16, PointField.FLOAT32, 1)]
STEP_COLOURS = [(0x80, 0x80, 0x80), (0xd0, 0x60, 0x20), (0x20, 0x60, 0xd0)]  # floor grey, then shelves


def packed_rgb(r, g, b):
    return struct.unpack("<f", struct.pack("<I", (r << 16) | (g << 8) | b))[0]


def step_points(step, n, rgb):
    """The n points step `step` adds: step 0 a 10 m x 10 m floor, then a wall segment per step."""
    side = max(1, math.ceil(math.sqrt(n)))
    colour = (packed_rgb(*STEP_COLOURS[min(step, 1 + step % 2)]),) if rgb else ()
    points = []
    for i in range(n):
        u, v = (i % side) / side, (i // side) / side
        if step == 0:
            points.append((10.0 * u, 10.0 * v, 0.0) + colour)
        else:
            # A shelf wall 2 m long and 2 m high, placed along the x axis, one per step.
            points.append((2.0 * (step - 1) + 2.0 * u, 5.0 + 0.1 * (step % 2), 2.0 * v) + colour)
    return points


def wait_for_subscribers(pub, topic, timeout_s):
    """Waits until someone subscribes, so that the first messages are not published into the void."""
    deadline = rospy.get_time() + timeout_s
    while pub.get_num_connections() == 0:
        if rospy.is_shutdown() or rospy.get_time() > deadline:
            sys.exit(f"growing_cloud_publisher: no subscriber on {topic} after {timeout_s} s")
        rospy.sleep(0.05)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--topic", default="/rtabmap/cloud_map", help="topic (default: RTAB-Map's assembled map)")
    parser.add_argument("--count", type=int, default=5, help="messages to publish, then exit")
    parser.add_argument("--points-per-step", type=int, default=2000, help="points each message adds")
    parser.add_argument("--rate", type=float, default=2.0, help="messages per second")
    parser.add_argument("--wait-subscriber", type=float, default=20.0,
                        help="seconds to wait for a subscriber before the first message (0: do not wait)")
    parser.add_argument("--rgb", action="store_true", help="also a packed colour per point (RTAB-Map's layout)")
    args = parser.parse_args(rospy.myargv()[1:])
    if args.count < 1 or args.points_per_step < 1 or args.rate <= 0:
        parser.error("--count and --points-per-step must be >= 1 and --rate > 0")

    # rospy's own SIGINT/SIGTERM handling requests a shutdown that Debian's rospy 1.15 did not
    # act on here (the loop went on publishing): exit on either signal instead.
    rospy.init_node("growing_cloud_publisher", disable_signals=True)
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda num, _: sys.exit(f"growing_cloud_publisher: stopped by signal {num}"))
    # latch: a subscriber that connects late still gets the newest map, as from RTAB-Map.
    pub = rospy.Publisher(args.topic, PointCloud2, queue_size=args.count, latch=True)
    if args.wait_subscriber > 0:
        wait_for_subscribers(pub, args.topic, args.wait_subscriber)
    rate = rospy.Rate(args.rate)
    points = []
    for step in range(args.count):
        points += step_points(step, args.points_per_step, args.rgb)
        header = Header(stamp=rospy.Time.now(), frame_id="map")
        pub.publish(point_cloud2.create_cloud(header, XYZRGB if args.rgb else XYZ, points))
        print(f"growing_cloud_publisher: message {step + 1}/{args.count}: {len(points)} points, "
              f"stamp {header.stamp.secs}.{header.stamp.nsecs:09d}", flush=True)
        rate.sleep()


if __name__ == "__main__":
    try:
        main()
    except rospy.ROSInterruptException:
        sys.exit("growing_cloud_publisher: interrupted")
