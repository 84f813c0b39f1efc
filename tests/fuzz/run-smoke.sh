#!/usr/bin/env bash
# run-smoke.sh FUZZER CORPUS_DIR SEEDS_DIR REGRESSIONS_DIR SECONDS
# A fresh corpus from the seeds, every saved crash replayed, then SECONDS of
# fuzzing. Exits non-zero on any finding; a crash input is left in CORPUS_DIR/..
set -euo pipefail
fuzzer=$1 corpus=$2 seeds=$3 regressions=$4 seconds=$5
rm -rf "$corpus"
mkdir -p "$corpus"
cp "$seeds"/* "$corpus"/
# Saved crashes (if any) must now be handled: run each once.
shopt -s nullglob
saved=("$regressions"/*)
if ((${#saved[@]})); then "$fuzzer" -runs=0 "${saved[@]}"; fi
cd "$(dirname "$corpus")"
exec "$fuzzer" "$corpus" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=1024 \
  -malloc_limit_mb=512 -print_final_stats=1
