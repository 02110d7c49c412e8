#!/bin/sh
# Regenerates every golden trace listed in goldens.txt with `phigs check --update`.
# Usage: tests/golden/regenerate.sh BUILD_DIR   (then review `git diff tests/golden`)
set -eu
build=${1:?usage: regenerate.sh BUILD_DIR}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
phigs="$build/phigs/cli/phigs"
grep -v '^#' "$here/goldens.txt" | while read -r program golden flags; do
  [ -n "$program" ] || continue
  # shellcheck disable=SC2086 # flags are words
  "$phigs" check "$root/structures/$program.phs" --expect-trace "$here/$golden" --update $flags
done
