#!/usr/bin/python3
"""Polls a directory as a map watcher would and prints every state a PCD is seen in.

For the "complete file" rule of `--watch` (docs/live-map.md): pointcloud_to_pcd writes in
place, so a poller can see a file before its writer is done. One line per new state of a
file: its size, mtime, whether its header is there yet, and how far its bytes are nonzero
(binary PCDs are sized in full first and filled through a memory map). Exits after SECONDS,
or once COUNT files have been seen complete (size > 0, header present, nothing changed in 1 s).

  watch_writes.py [--dir $LIVE_MAP_DIR] [--seconds 60] [--count N]
(`scripts/ros-live-map --out OUT ... -- /usr/bin/python3 scripts/ros/watch_writes.py --count N`)
"""
import argparse
import os
import sys
import time


def state(path):
    st = os.stat(path)
    with open(path, "rb") as f:
        data = f.read()
    return st.st_size, st.st_mtime_ns, data.startswith(b"# .PCD") or data.startswith(b"VERSION"), len(data.rstrip(b"\0"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", default=os.environ.get("LIVE_MAP_DIR"), help="directory (default: $LIVE_MAP_DIR)")
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--count", type=int, default=0, help="stop once this many files are complete (0: run --seconds)")
    args = parser.parse_args()
    if not args.dir:
        parser.error("--dir or $LIVE_MAP_DIR is needed")
    start = time.monotonic()
    last = {}  # name -> (state, monotonic time it was first seen in)
    done = set()
    while time.monotonic() - start < args.seconds and (args.count == 0 or len(done) < args.count):
        now = time.monotonic()
        for name in sorted(os.listdir(args.dir)):
            try:
                s = state(os.path.join(args.dir, name))
            except FileNotFoundError:
                continue
            if name not in last or last[name][0] != s:
                last[name] = (s, now)
                size, mtime_ns, header, nonzero = s
                print(f"{now - start:8.4f} s {name}: size {size}, mtime {mtime_ns / 1e9:.4f}, "
                      f"header {'yes' if header else 'no'}, nonzero bytes up to {nonzero}", flush=True)
            elif name not in done and s[0] > 0 and s[2] and now - last[name][1] > 1.0:
                done.add(name)
        time.sleep(0.0002)
    print(f"watch_writes: {len(done)} files complete after {time.monotonic() - start:.1f} s", flush=True)
    return 0 if args.count == 0 or len(done) >= args.count else 1


if __name__ == "__main__":
    sys.exit(main())
