#!/usr/bin/python3
"""bench/run-bench's table: handloco (Google Benchmark JSON) against the PyTorch peer (pytorch_peer.py JSON).

    bench_table.py FRAME.json TRAIN.json PYTORCH.json [HANDLOCO_COLUMN_TITLE]

Both sides are timed the same way: mean time per call over a block of calls,
median over repetitions; wall clock and process CPU time. On a machine shared
with other work the CPU time is the fair figure (wall time then includes the
time the process waited for a core); on an idle machine they agree.
"""

import json
import statistics
import sys

SCALE_US = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}


def gbench(path):
    with open(path) as f:
        doc = json.load(f)
    return doc["context"], doc["benchmarks"]


def runs_of(benchmarks, name, aggregate=None):
    out = []
    for b in benchmarks:
        if b.get("run_name", b["name"]).split("/")[0] != name:
            continue
        if aggregate is None and b.get("run_type", "iteration") == "iteration":
            out.append(b)
        elif aggregate is not None and b.get("aggregate_name") == aggregate:
            out.append(b)
    return out


def times_us(b):
    return b["real_time"] * SCALE_US[b["time_unit"]], b["cpu_time"] * SCALE_US[b["time_unit"]]


def both(wall, cpu, unit, digits=2):
    return f"{cpu:.{digits}f} {unit} CPU / {wall:.{digits}f} {unit} wall"


def main():
    frame_path, train_path, torch_path = sys.argv[1:4]
    title = sys.argv[4] if len(sys.argv) > 4 else "handloco (C++, 1 thread)"
    context, frame = gbench(frame_path)
    _, train = gbench(train_path)
    with open(torch_path) as f:
        peer = json.load(f)

    def median(name):
        runs = runs_of(frame, name, "median")
        return times_us(runs[0]) if runs else (float("nan"), float("nan"))

    fw, fc = median("BM_FeaturesAndInference")
    iw, ic = median("BM_Inference")
    ew, ec = median("BM_FeatureExtraction")
    bw, bc = median("BM_BatchForward")
    aw, ac = median("BM_BatchFeaturesAndInference")
    tf = peer["single_frame_forward"]["best"]
    tb = peer["batch_forward"]
    frames = tb["frames"]

    rows = [
        ("single frame: features + inference (target ≤ 2 µs)", both(fw, fc, "µs"),
         both(tf["wall_us"], tf["cpu_us"], "µs", 1) + " (forward only)",
         f"**{tf['cpu_us'] / fc:.1f}×** CPU, {tf['wall_us'] / fw:.1f}× wall (target ≥ 15×)"),
        ("single frame: inference only", both(iw, ic, "µs"), both(tf["wall_us"], tf["cpu_us"], "µs", 1),
         f"{tf['cpu_us'] / ic:.1f}× CPU, {tf['wall_us'] / iw:.1f}× wall"),
        ("single frame: feature extraction only", both(ew, ec, "µs"), "—", ""),
        (f"batch of {frames} frames: forward", both(bw / 1e3, bc / 1e3, "ms"),
         both(tb["wall_ms"], tb["cpu_ms"], "ms"), f"{tb['cpu_ms'] / (bc / 1e3):.1f}× CPU"),
        (f"batch of {frames} frames: features + inference", both(aw / 1e3, ac / 1e3, "ms"), "—",
         f"{frames / (ac / 1e6):,.0f} frames/s CPU"),
    ]
    for name, key, label in (("BM_TrainReferenceRecipe", "train_reference_recipe",
                              "training, reference recipe (early stopping, patience 10)"),
                             ("BM_Train100Epochs", "train_100_epochs", "training, exactly 100 epochs")):
        runs = runs_of(train, name)
        wall = statistics.median(times_us(r)[0] / 1e6 for r in runs)
        cpu = statistics.median(times_us(r)[1] / 1e6 for r in runs)
        acc = statistics.median(r["val_accuracy"] for r in runs)
        epochs = statistics.median(r["epochs"] for r in runs)
        p = peer[key]
        p_cpu = statistics.median(p["all_cpu_seconds"])
        p_wall = statistics.median(p["all_seconds"])
        p_acc = statistics.median(p["all_val_accuracy"])
        rows.append((label,
                     f"{both(wall, cpu, 's')}; {epochs:.0f} epochs; val acc {100 * acc:.2f} %",
                     f"{both(p_wall, p_cpu, 's')}; {p['epochs']} epochs; val acc {100 * p_acc:.2f} %",
                     f"**{p_cpu / cpu:.1f}×** CPU, {p_wall / wall:.1f}× wall; per epoch "
                     f"{(p_cpu / p['epochs']) / (cpu / epochs):.1f}× CPU; Δacc {100 * (acc - p_acc):+.2f} pt "
                     f"(target ≥ 5× at ±0.5 pt)"))

    # Google Benchmark reports no load average on Windows (a Windows build under Wine included).
    load = ", ".join(f"{x:.1f}" for x in context.get("load_avg", [])) or "not reported"
    print(f"machine: {context.get('num_cpus')} CPUs at {context.get('mhz_per_cpu')} MHz, load average "
          f"{load} at the start; "
          f"PyTorch {peer['torch']} with {peer['threads']} thread(s); data {peer['frames']} frames "
          f"({peer['train_frames']} train / {peer['validation_frames']} validation)\n")
    print(f"| measurement | {title} | PyTorch peer | PyTorch ÷ handloco |")
    print("|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    sf = peer["single_frame_forward"]
    print(f"\nPyTorch single-frame forward CPU: no_grad {sf['no_grad']['cpu_us']:.1f} µs, inference_mode "
          f"{sf['inference_mode']['cpu_us']:.1f} µs (the faster is used). Training runs, CPU s: reference recipe "
          f"{[round(x, 2) for x in peer['train_reference_recipe']['all_cpu_seconds']]}, 100 epochs "
          f"{[round(x, 2) for x in peer['train_100_epochs']['all_cpu_seconds']]}; their val accuracy: "
          f"{[round(100 * x, 2) for x in peer['train_reference_recipe']['all_val_accuracy']]} % and "
          f"{[round(100 * x, 2) for x in peer['train_100_epochs']['all_val_accuracy']]} %.")


if __name__ == "__main__":
    main()
