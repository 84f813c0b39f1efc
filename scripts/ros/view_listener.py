#!/usr/bin/python3
"""Logs the operator's view that handloco publishes (`--robot ros`), as the robot's stack sees it.

Subscribes to the view's geometry_msgs/PoseStamped (--topic) and writes each message to --log;
for each it also looks up the TF map -> view frame at exactly the message's stamp (and the
eye, view frame -> view frame + "_eye"), waiting at most --tf-timeout seconds:

  stamp_ns,x,y,z,qx,qy,qz,qw,frame_id,tf_x,tf_y,tf_z,tf_qx,tf_qy,tf_qz,tf_qw,eye_x,eye_y,eye_z,eye_qx,eye_qy,eye_qz,eye_qw

(the tf_* or eye_* cells empty where tf2 has no such transform). Floats repr(), full precision.
With --ready FILE it writes FILE once the master lists it as a subscriber of the topic and of
/tf (start the publisher after that and it misses nothing). On SIGTERM or SIGINT it logs
what it already received, flushes and exits. Debian's /usr/bin/python3 (rospy, tf2_ros).

  view_listener.py --log CSV [--topic /handloco/view] [--map map] [--view handloco_view]
                   [--tf-timeout 0.5] [--ready FILE]
"""
import argparse
import queue
import signal
import sys
import time

import rosgraph
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped

HEADER = ("stamp_ns,x,y,z,qx,qy,qz,qw,frame_id,tf_x,tf_y,tf_z,tf_qx,tf_qy,tf_qz,tf_qw,"
          "eye_x,eye_y,eye_z,eye_qx,eye_qy,eye_qz,eye_qw")


def transform_cells(buffer, parent, child, stamp, timeout):
    try:
        t = buffer.lookup_transform(parent, child, stamp, rospy.Duration(timeout)).transform
    except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException,
            tf2_ros.TransformException):
        return [""] * 7
    return [repr(v) for v in (t.translation.x, t.translation.y, t.translation.z,
                              t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w)]


def subscribed(topics):
    """Whether the master lists this node as a subscriber of every topic in `topics`."""
    me = rospy.get_name()
    try:
        _, subscribers, _ = rosgraph.Master(me).getSystemState()
    except Exception:  # the master busy or gone: not yet
        return False
    listed = {topic for topic, nodes in subscribers if me in nodes}
    return all(t in listed for t in topics)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--log", required=True)
    parser.add_argument("--topic", default="/handloco/view")
    parser.add_argument("--map", default="map")
    parser.add_argument("--view", default="handloco_view", help="the view's TF frame (its eye: VIEW_eye)")
    parser.add_argument("--tf-timeout", type=float, default=0.5, help="seconds to wait for a view's TF")
    parser.add_argument("--ready", help="written once subscribed")
    args = parser.parse_args(rospy.myargv()[1:])

    stop = []
    rospy.init_node("view_listener", anonymous=True, disable_signals=True)
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.append(True))

    buffer = tf2_ros.Buffer(cache_time=rospy.Duration(60.0))
    tf2_ros.TransformListener(buffer)
    received = queue.Queue()  # the callbacks only queue: the lookups wait, in this thread
    rospy.Subscriber(args.topic, PoseStamped, received.put, queue_size=None)

    topic = rosgraph.names.resolve_name(args.topic, rospy.get_name())
    if args.ready:
        deadline = time.monotonic() + 10.0
        while not subscribed([topic, "/tf"]):
            if stop or time.monotonic() > deadline:
                sys.exit(f"view_listener: the master does not list this node on {topic} and /tf after 10 s")
            time.sleep(0.05)
        with open(args.ready, "w") as ready:
            ready.write(rospy.get_name() + "\n")

    eye = args.view + "_eye"
    count = with_tf = with_eye = 0
    with open(args.log, "w", buffering=1) as log:
        log.write(HEADER + "\n")
        while True:
            try:
                msg = received.get(timeout=0.05)
            except queue.Empty:
                if stop:
                    break
                continue
            stamp = msg.header.stamp
            p, q = msg.pose.position, msg.pose.orientation
            row = [str(stamp.to_nsec())] + [repr(v) for v in (p.x, p.y, p.z, q.x, q.y, q.z, q.w)] + [msg.header.frame_id]
            # Once stopping, what is not in the buffer yet will not come: do not wait for it.
            timeout = 0.0 if stop else args.tf_timeout
            tf_cells = transform_cells(buffer, args.map, args.view, stamp, timeout)
            eye_cells = transform_cells(buffer, args.view, eye, stamp, timeout)
            with_tf += tf_cells[0] != ""
            with_eye += eye_cells[0] != ""
            log.write(",".join(row + tf_cells + eye_cells) + "\n")
            count += 1
    print(f"view_listener: {count} views logged ({with_tf} with the TF, {with_eye} with the eye) to {args.log}",
          flush=True)
    rospy.signal_shutdown("done")


if __name__ == "__main__":
    main()
