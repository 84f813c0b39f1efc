#!/usr/bin/python3
"""The PyTorch peer of handloco's trainer and classifier, for bench/run-bench.

Same data (bench.features.csv from handloco_bench_data: the paper168 features
of the same 4,312 frames, with the trainer's own train/validation split), same
network (168 -> 128 -> 64 -> 3, ReLU, softmax inside the cross-entropy), same
recipe (normalisation from the train split with the std floored at 1e-3,
He-uniform / Glorot-uniform init with zero biases, Adam lr 1e-3, betas
0.9/0.999, eps 1e-8, batch 32 in a fresh random order each epoch, up to 100
epochs, early stopping on validation loss with patience 10 restoring the best
weights). Batches are sliced from tensors (faster than a DataLoader).

Runs under Debian's /usr/bin/python3 with python3-torch (PyTorch 1.13).
Prints one JSON object (also written to --out).
"""

import argparse
import copy
import csv
import json
import math
import statistics
import time

import numpy as np
import torch
from torch import nn

CLASSES = ["fist", "pointing", "unknown"]


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    body = rows[1:]
    x = np.array([[float(v) for v in r[2:]] for r in body], dtype=np.float32)
    y = np.array([CLASSES.index(r[1]) for r in body], dtype=np.int64)
    train = np.array([r[0] == "train" for r in body])
    return x, y, train


def make_model(width, hidden, classes):
    layers, last = [], width
    for h in hidden:
        layers += [nn.Linear(last, h), nn.ReLU()]
        last = h
    layers.append(nn.Linear(last, classes))
    model = nn.Sequential(*layers)
    linears = [m for m in model if isinstance(m, nn.Linear)]
    with torch.no_grad():
        for i, m in enumerate(linears):
            fan_out, fan_in = m.weight.shape
            bound = math.sqrt(6.0 / fan_in) if i + 1 < len(linears) else math.sqrt(6.0 / (fan_in + fan_out))
            m.weight.uniform_(-bound, bound)
            m.bias.zero_()
    return model


def train(xt, yt, xv, yv, args, seed):
    torch.manual_seed(seed)
    model = make_model(xt.shape[1], args.hidden, len(CLASSES))
    opt = torch.optim.Adam(model.parameters(), lr=args.lr, betas=(0.9, 0.999), eps=1e-8)
    loss_fn = nn.CrossEntropyLoss()
    generator = torch.Generator().manual_seed(seed)
    n = xt.shape[0]
    best_loss, best_state, best_epoch, bad = math.inf, None, 0, 0
    history = []
    start, cpu_start = time.perf_counter(), time.process_time()
    for epoch in range(1, args.epochs + 1):
        model.train()
        order = torch.randperm(n, generator=generator)
        total, correct = 0.0, 0
        for first in range(0, n, args.batch):
            idx = order[first:first + args.batch]
            xb, yb = xt[idx], yt[idx]
            opt.zero_grad(set_to_none=True)
            out = model(xb)
            loss = loss_fn(out, yb)
            loss.backward()
            opt.step()
            total += loss.item() * len(idx)
            correct += (out.argmax(1) == yb).sum().item()
        model.eval()
        with torch.no_grad():
            out = model(xv)
            val_loss = loss_fn(out, yv).item()
            val_acc = (out.argmax(1) == yv).float().mean().item()
        history.append((epoch, total / n, correct / n, val_loss, val_acc))
        if val_loss < best_loss:
            best_loss, best_state, best_epoch, bad = val_loss, copy.deepcopy(model.state_dict()), epoch, 0
        else:
            bad += 1
            if args.patience_run and bad >= args.patience:
                break
    seconds = time.perf_counter() - start
    cpu_seconds = time.process_time() - cpu_start
    model.load_state_dict(best_state)
    model.eval()
    with torch.no_grad():
        val_acc = (model(xv).argmax(1) == yv).float().mean().item()
    return model, {"seconds": seconds, "cpu_seconds": cpu_seconds, "epochs": len(history), "best_epoch": best_epoch,
                   "val_loss": best_loss, "val_accuracy": val_acc, "s_per_epoch": seconds / len(history)}


def time_per_call(fn, calls, blocks=10, warmup=200):
    """As Google Benchmark's repetitions: the mean time per call over each block
    of calls, then the median over the blocks; wall clock and process CPU time
    (the CPU figure is the fair one on a machine shared with other work)."""
    for _ in range(warmup):
        fn()
    per_block = max(1, calls // blocks)
    wall, cpu = [], []
    for _ in range(blocks):
        w0, c0 = time.perf_counter_ns(), time.process_time_ns()
        for _ in range(per_block):
            fn()
        wall.append((time.perf_counter_ns() - w0) / per_block)
        cpu.append((time.process_time_ns() - c0) / per_block)
    return {"wall_us": statistics.median(wall) / 1000.0, "cpu_us": statistics.median(cpu) / 1000.0}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--features", required=True, help="bench.features.csv from handloco_bench_data")
    p.add_argument("--out", help="also write the JSON here")
    p.add_argument("--threads", type=int, default=0, help="torch threads (0: PyTorch's default)")
    p.add_argument("--repetitions", type=int, default=3, help="trainings per variant (the median is reported)")
    p.add_argument("--calls", type=int, default=20000, help="timed single-frame forwards")
    p.add_argument("--epochs", type=int, default=100)
    p.add_argument("--batch", type=int, default=32)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--patience", type=int, default=10)
    p.add_argument("--std-floor", type=float, default=1e-3)
    p.add_argument("--hidden", type=int, nargs="+", default=[128, 64])
    args = p.parse_args()
    if args.threads > 0:
        torch.set_num_threads(args.threads)

    x, y, is_train = load(args.features)
    mean = x[is_train].astype(np.float64).mean(axis=0)
    std = np.maximum(x[is_train].astype(np.float64).std(axis=0), args.std_floor)
    xn = ((x - mean.astype(np.float32)) / std.astype(np.float32)).astype(np.float32)
    xt, yt = torch.from_numpy(xn[is_train]), torch.from_numpy(y[is_train])
    xv, yv = torch.from_numpy(xn[~is_train]), torch.from_numpy(y[~is_train])

    result = {"torch": torch.__version__, "threads": torch.get_num_threads(), "frames": int(x.shape[0]),
              "train_frames": int(xt.shape[0]), "validation_frames": int(xv.shape[0])}
    model = None
    for name, early in (("train_reference_recipe", True), ("train_100_epochs", False)):
        args.patience_run = early
        runs = []
        for rep in range(args.repetitions):
            model, r = train(xt, yt, xv, yv, args, seed=1 + rep)
            runs.append(r)
        runs.sort(key=lambda r: r["seconds"])
        median = dict(runs[len(runs) // 2])
        median["all_seconds"] = [r["seconds"] for r in runs]
        median["all_cpu_seconds"] = [r["cpu_seconds"] for r in runs]
        median["all_val_accuracy"] = [r["val_accuracy"] for r in runs]
        result[name] = median

    model.eval()
    one = xv[0:1].clone()
    with torch.no_grad():
        no_grad = time_per_call(lambda: model(one), args.calls)
    with torch.inference_mode():
        inference = time_per_call(lambda: model(one), args.calls)
        all_frames = torch.from_numpy(xn)
        batch = time_per_call(lambda: model(all_frames), 40, blocks=10, warmup=5)
    best = min(no_grad, inference, key=lambda t: t["cpu_us"])
    result["single_frame_forward"] = {"no_grad": no_grad, "inference_mode": inference, "best": best}
    result["batch_forward"] = {"frames": int(x.shape[0]), "wall_ms": batch["wall_us"] / 1e3,
                               "cpu_ms": batch["cpu_us"] / 1e3}
    text = json.dumps(result, indent=2)
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
