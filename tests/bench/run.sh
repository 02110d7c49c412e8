#!/bin/sh
# Runs every phigs benchmark in a Release build directory:
#   tests/bench/run.sh [BUILD_DIR] [extra Google Benchmark flags...]
# Default BUILD_DIR is build/release. Configure it with
#   cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release && cmake --build build/release -j2
# or simply `cmake --build <dir> --target bench`. Traversal ratios use CPU time and the median
# of 5 repetitions, so a busy machine disturbs them less (but still does: see docs/performance.md).
set -eu
build=${1:-build/release}
[ $# -gt 0 ] && shift
dir="$build/tests/bench"
for exe in bench_traversal bench_editing; do
  if [ ! -x "$dir/$exe" ]; then
    echo "run.sh: $dir/$exe not found: build the '$exe' target first" >&2
    exit 2
  fi
done
echo "== bench_traversal (T1/T2 vs the naive baseline) =="
"$dir/bench_traversal" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
echo
echo "== bench_editing (10^4 / 10^5 / 10^6, complexity fits) =="
"$dir/bench_editing" "$@"
