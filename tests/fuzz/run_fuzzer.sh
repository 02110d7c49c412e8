#!/bin/sh
# Builds the libFuzzer target with clang and fuzzes the structure program parser and
# interpreter for a bounded time, starting from the checked-in corpus (which is read, never
# written: new inputs go to a scratch directory).
# Usage: tests/fuzz/run_fuzzer.sh [SECONDS] [BUILD_DIR] [script|archive]
#   SECONDS defaults to 60, BUILD_DIR to build-fuzz (configured with clang++-14 or clang++);
#   script (the default) fuzzes programs, archive the archive reader with forged archives.
set -eu
seconds=${1:-60}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${2:-$root/build-fuzz}
target=fuzz_${3:-script}
cxx=$(command -v clang++-14 || command -v clang++)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
  -DPHIGS_WITH_VTK=OFF -DPHIGS_BUILD_BENCHMARKS=OFF -DPHIGS_BUILD_EXAMPLES=OFF -DPHIGS_SANITIZE=ON \
  -DPHIGS_BUILD_FUZZERS=ON >/dev/null
ninja -C "$build" -j2 "$target"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$build/tests/fuzz/$target" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$build/$target-" "$scratch" "$here/corpus"
