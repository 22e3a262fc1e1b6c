#!/usr/bin/env bash
# FEM solver speed (docs/performance.md, "FEM solver speed"): runs fem_solver
# alone on the benchmark blocks with OMP_NUM_THREADS=1, then 2, and prints
# element-cycles per second = elements x steps / wall time, for the whole run
# (the process from start to exit: reading the case, meshing, the 1007 cycles,
# the two snapshots and the summary) and for the cycles alone (the summary's
# compute_seconds: the time spent in Solver::advance_to).
#   scripts/bench_fem.sh [CASE ...]     default: bench_block bench_block_100k
# Environment: THREADS (default "1 2"), REPEAT (runs of each, default 1),
# FULL_INTEGRATION=1 (every brick fully integrated: the case with
# 'full_integration { }' added to its fem block; the case column then ends
# in +full), AWJ_BIN_DIR (a folder holding fem_solver; default build/bin,
# built if needed).
# Each line also gives the 1-minute load average just before the run: on a
# shared machine a figure means little without it.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [[ -z ${AWJ_BIN_DIR:-} ]]; then
  export AWJ_BIN_DIR=$root/build/bin
  "$root/scripts/setup.sh" fem_solver
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

number() { sed -n "s/.*\"$1\": \([-0-9.eE+]*\).*/\1/p" "$2" | head -n 1; }

printf '%-18s %7s %5s %8s %6s %8s %10s %12s %12s\n' \
  case threads load elements steps wall_s compute_s Mcyc/s_wall Mcyc/s_comp
for name in "${@:-bench_block bench_block_100k}"; do
  for c in $name; do
    file=$c
    [[ -f $file ]] || file=$root/cases/$c.textproto
    [[ -f $file ]] || { echo "bench_fem: no case '$c'" >&2; exit 2; }
    label=$c
    if [[ ${FULL_INTEGRATION:-0} == 1 ]]; then
      grep -q '^fem {$' "$file" || { echo "bench_fem: $file has no 'fem {' line to add full_integration to" >&2; exit 2; }
      sed 's/^fem {$/fem {\n  full_integration { }/' "$file" >"$work/$c.full.textproto"
      file=$work/$c.full.textproto label=$c+full
    fi
    for threads in ${THREADS:-1 2}; do
      for ((r = 0; r < ${REPEAT:-1}; ++r)); do
        load=$(cut -d ' ' -f 1 /proc/loadavg)
        out=$work/$c.$threads.$r
        start=$(date +%s.%N)
        OMP_NUM_THREADS=$threads OMP_WAIT_POLICY=PASSIVE OMP_PROC_BIND=${OMP_PROC_BIND:-false} \
          "$AWJ_BIN_DIR/fem_solver" --case "$file" --out "$out" >"$work/log" 2>&1 ||
          { echo "bench_fem: $c failed:" >&2; tail -n 5 "$work/log" >&2; exit 1; }
        end=$(date +%s.%N)
        summary=$out/fem_solver_summary.json
        elements=$(number elements "$summary") steps=$(number steps "$summary")
        compute=$(number compute_seconds "$summary")
        awk -v c="$label" -v t="$threads" -v l="$load" -v e="$elements" -v s="$steps" -v a="$start" -v b="$end" \
            -v k="$compute" 'BEGIN { w = b - a
          printf "%-18s %7d %5.2f %8d %6d %8.2f %10.2f %12.2f %12.2f\n", c, t, l, e, s, w, k, e * s / w / 1e6, e * s / k / 1e6 }'
      done
    done
  done
done
