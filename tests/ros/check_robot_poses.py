#!/usr/bin/python3
"""Checks `handloco xr --robot ros` against what the robot published and what its stack received.

  check_robot_poses.py --trajectory OUT/xr/trajectory.csv --published OUT/published.csv
                       --views OUT/views.csv [--axes z_up] [--stale-ms 500] [--tolerance 1e-6]
                       [--min-robot-fraction 0.8] [--stall SECONDS]

The robot: every trajectory row with a robot (robot_stamp_ns not empty) must name a stamp the
publisher logged (scripts/ros/moving_robot_publisher.py, map frame), its base and tool poses
equal to that row's after map.axes (world = C map; z_up: (x, y, z) -> (-y, z, -x)) within
--tolerance (metres; radians for orientations, sign-insensitive), robot_stale equal to
robot_age_s * 1000 > --stale-ms, and at least --min-robot-fraction of the rows must have one.

The view: every trajectory row's view (view_* columns, world frame) must have been published
(scripts/ros/view_listener.py's log): the message of the frame's ROS time, stamp = t_ns +
one offset for the whole session (found from the data), its pose the view in the map frame
(C^-1 applied) within --tolerance, and the TF map -> view at that stamp the same. The robot's
age on a row must then be that stamp minus the robot's stamp (not below 0), within 1 us.

--stall SECONDS (the publisher stalled that long): some rows stale, the oldest pose at least
half the stall old, and fresh rows again after the stale ones. Without it, stale rows are
only reported (a loaded machine can hold a publisher up).

Prints the figures (rows compared, worst errors) and exits 1 naming every failed check.
"""
import argparse
import csv
import math
import sys

POSE = ("x", "y", "z", "qx", "qy", "qz", "qw")
C_ZUP = ((0.0, -1.0, 0.0), (0.0, 0.0, 1.0), (-1.0, 0.0, 0.0))  # world_from_map, z_up (rows)


def mat_vec(m, v):
    return tuple(sum(m[i][j] * v[j] for j in range(3)) for i in range(3))


def transpose(m):
    return tuple(tuple(m[j][i] for j in range(3)) for i in range(3))


def quat_of_matrix(m):
    """(x, y, z, w) of a rotation matrix (Shepperd's method)."""
    t = m[0][0] + m[1][1] + m[2][2]
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        return ((m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, 0.25 * s)
    i = max(range(3), key=lambda k: m[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1.0 + m[i][i] - m[j][j] - m[k][k]) * 2
    q = [0.0] * 4
    q[i] = 0.25 * s
    q[j] = (m[j][i] + m[i][j]) / s
    q[k] = (m[k][i] + m[i][k]) / s
    q[3] = (m[k][j] - m[j][k]) / s
    return tuple(q)


def q_mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def angle_between(a, b):
    """The rotation angle between unit quaternions a and b (sign-insensitive), precise near 0."""
    s = 1.0 if sum(x * y for x, y in zip(a, b)) >= 0 else -1.0
    d = math.sqrt(sum((x - s * y) ** 2 for x, y in zip(a, b)))
    p = math.sqrt(sum((x + s * y) ** 2 for x, y in zip(a, b)))
    return 4.0 * math.atan2(d, p)


def distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


class Axes:
    def __init__(self, name):
        self.world_from_map = C_ZUP if name == "z_up" else ((1.0, 0, 0), (0, 1.0, 0), (0, 0, 1.0))
        self.map_from_world = transpose(self.world_from_map)
        self.q_world_from_map = quat_of_matrix(self.world_from_map)
        qx, qy, qz, qw = self.q_world_from_map
        self.q_map_from_world = (-qx, -qy, -qz, qw)

    def to_world(self, pose):
        p, q = pose
        return mat_vec(self.world_from_map, p), q_mul(self.q_world_from_map, q)

    def to_map(self, pose):
        p, q = pose
        return mat_vec(self.map_from_world, p), q_mul(self.q_map_from_world, q)


def pose_of(row, prefix, names=POSE):
    cells = [row[prefix + n] for n in names]
    if any(c == "" for c in cells):
        return None
    v = [float(c) for c in cells]
    return tuple(v[:3]), tuple(v[3:])


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


class Worst:
    """The worst position and orientation errors of one comparison, and where."""

    def __init__(self, what):
        self.what, self.count, self.position, self.angle, self.at = what, 0, 0.0, 0.0, None

    def add(self, got, want, where):
        dp, da = distance(got[0], want[0]), angle_between(got[1], want[1])
        self.count += 1
        if max(dp, da) > max(self.position, self.angle):
            self.at = where
        self.position, self.angle = max(self.position, dp), max(self.angle, da)
        return dp, da

    def line(self):
        return f"{self.what}: {self.count} compared, worst {self.position:.3g} m, {self.angle:.3g} rad"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trajectory", required=True)
    parser.add_argument("--published", required=True)
    parser.add_argument("--views", required=True)
    parser.add_argument("--axes", default="z_up", choices=("z_up", "y_up"))
    parser.add_argument("--stale-ms", type=float, default=500.0)
    parser.add_argument("--tolerance", type=float, default=1e-6)
    parser.add_argument("--min-robot-fraction", type=float, default=0.8)
    parser.add_argument("--stall", type=float, default=None, help="seconds the publisher stalled")
    args = parser.parse_args()
    axes = Axes(args.axes)
    tol = args.tolerance
    failures = []

    def fail(message):
        failures.append(message)
        print("check_robot_poses: FAIL: " + message)

    rows = read_csv(args.trajectory)
    published = {int(r["stamp_ns"]): r for r in read_csv(args.published)}
    views = read_csv(args.views)
    if not rows:
        sys.exit("check_robot_poses: FAIL: no rows in " + args.trajectory)
    for column in ("t_ns", "view_px", "robot_stamp_ns", "robot_age_s", "robot_stale", "robot_x", "tool_qw"):
        if column not in rows[0]:
            sys.exit(f"check_robot_poses: FAIL: {args.trajectory} has no column {column}")

    # --- the robot ---
    base_worst, tool_worst = Worst("robot base vs published"), Worst("robot tool vs published")
    with_robot = unknown_stamp = without_tool = stale_mismatch = bad = 0
    for i, row in enumerate(rows):
        if row["robot_stamp_ns"] == "":
            continue
        with_robot += 1
        stamp = int(row["robot_stamp_ns"])
        ref = published.get(stamp)
        if ref is None:
            unknown_stamp += 1
            continue
        where = f"row {i + 2} (stamp {stamp})"
        db = base_worst.add(pose_of(row, "robot_"), axes.to_world(pose_of(ref, "base_")), where)
        tool = pose_of(row, "tool_")
        ref_tool = pose_of(ref, "tool_")
        if ref_tool is not None and tool is None:
            without_tool += 1
        elif tool is not None and ref_tool is not None:
            dt = tool_worst.add(tool, axes.to_world(ref_tool), where)
            db = (max(db[0], dt[0]), max(db[1], dt[1]))
        if max(db) > tol:
            bad += 1
        age = float(row["robot_age_s"])
        if (row["robot_stale"] == "1") != (age * 1e3 > args.stale_ms):
            stale_mismatch += 1
    fraction = with_robot / len(rows)
    print(f"check_robot_poses: {len(rows)} trajectory rows, {with_robot} with the robot ({100 * fraction:.1f} %); "
          f"{len(published)} poses published")
    print("check_robot_poses: " + base_worst.line())
    print("check_robot_poses: " + tool_worst.line())
    if fraction < args.min_robot_fraction:
        fail(f"only {100 * fraction:.1f} % of the rows have the robot (expected >= {100 * args.min_robot_fraction:.0f} %)")
    if unknown_stamp:
        fail(f"{unknown_stamp} rows name a robot stamp the publisher never logged")
    if without_tool:
        fail(f"{without_tool} rows have the robot but no tool")
    if bad:
        fail(f"{bad} rows' robot poses differ from the published ones by more than {tol:g} "
             f"(worst at {base_worst.at or tool_worst.at})")
    if stale_mismatch:
        fail(f"{stale_mismatch} rows' robot_stale disagrees with robot_age_s > {args.stale_ms:g} ms")

    # --- the view ---
    view_stamps = {}
    for v in views:
        view_stamps.setdefault(int(v["stamp_ns"]), v)
    t_first = int(rows[0]["t_ns"])
    ts = [int(r["t_ns"]) for r in rows]
    # The session's offset t_ns -> ROS time: the one (of the first views' stamps against the
    # first row) under which most rows find their view.
    best_offset, best_hits = None, -1
    for v in views[:100]:
        offset = int(v["stamp_ns"]) - t_first
        hits = sum(1 for t in ts if t + offset in view_stamps)
        if hits > best_hits:
            best_offset, best_hits = offset, hits
    pose_worst, tf_worst = Worst("view vs PoseStamped"), Worst("view vs TF map -> view")
    missing = no_tf = wrong_frame = off = age_off = 0
    worst_age_error = 0.0
    for i, row in enumerate(rows):
        stamp = ts[i] + (best_offset or 0)
        v = view_stamps.get(stamp)
        if v is None:
            missing += 1
            continue
        where = f"row {i + 2} (view stamp {stamp})"
        want = axes.to_map(pose_of(row, "view_", ("px", "py", "pz", "qx", "qy", "qz", "qw")))
        errors = list(pose_worst.add(pose_of(v, ""), want, where))
        if v["frame_id"] != "map":
            wrong_frame += 1
        tf = pose_of(v, "tf_")
        if tf is None:
            no_tf += 1
        else:
            errors += tf_worst.add(tf, want, where)
        if max(errors) > tol:
            off += 1
        if row["robot_stamp_ns"] != "":
            expected = max(0, stamp - int(row["robot_stamp_ns"])) * 1e-9
            error = abs(float(row["robot_age_s"]) - expected)
            worst_age_error = max(worst_age_error, error)
            age_off += error > 1e-6
    eyes = sum(1 for v in views if v.get("eye_x", "") != "")
    print(f"check_robot_poses: {len(views)} views received, {len(rows) - missing} of {len(rows)} rows matched "
          f"(stamp = t_ns + {best_offset} ns), {eyes} with the eye's TF")
    print("check_robot_poses: " + pose_worst.line())
    print("check_robot_poses: " + tf_worst.line())
    print(f"check_robot_poses: robot_age_s vs view stamp - robot stamp: worst {worst_age_error:.3g} s")
    if missing:
        fail(f"{missing} of {len(rows)} rows' views were not received (none stamped t_ns + {best_offset} ns)")
    if wrong_frame:
        fail(f"{wrong_frame} views' frame_id is not map")
    if no_tf:
        fail(f"{no_tf} views had no TF map -> view at their stamp")
    if off:
        fail(f"{off} views differ from the trajectory's by more than {tol:g} "
             f"(worst at {pose_worst.at or tf_worst.at})")
    if age_off:
        fail(f"{age_off} rows' robot_age_s differs from their frame's ROS time minus the robot's stamp by > 1 us")

    # --- the stall ---
    ages = [(i, float(r["robot_age_s"]), r["robot_stale"] == "1") for i, r in enumerate(rows) if r["robot_stamp_ns"] != ""]
    stale = [i for i, _, s in ages if s]
    oldest = max((a for _, a, _ in ages), default=0.0)
    fresh = sorted(a for _, a, s in ages if not s)
    median_fresh = fresh[len(fresh) // 2] if fresh else float("nan")
    print(f"check_robot_poses: {len(stale)} rows stale, the oldest pose {oldest:.3f} s old; "
          f"median age of the fresh rows {1e3 * median_fresh:.1f} ms")
    if args.stall is not None:
        if not stale:
            fail(f"no row is stale although the publisher stalled for {args.stall:g} s")
        else:
            before = sum(1 for i, _, s in ages if not s and i < stale[0])
            after = sum(1 for i, _, s in ages if not s and i > stale[-1])
            print(f"check_robot_poses: stale rows {stale[0] + 2}..{stale[-1] + 2}; {before} fresh rows before, {after} after")
            if oldest < 0.5 * args.stall:
                fail(f"the oldest pose is {oldest:.3f} s old; a {args.stall:g} s stall should reach {0.5 * args.stall:g} s")
            if after == 0:
                fail("no fresh row after the stall: the robot did not come back")
    elif stale:  # a loaded machine can hold the publisher up; said, not failed
        print(f"check_robot_poses: note: {len(stale)} rows stale though the publisher did not stall")

    if failures:
        print(f"check_robot_poses: {len(failures)} check(s) failed")
        return 1
    print("check_robot_poses: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
