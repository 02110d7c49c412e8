#!/usr/bin/env bash
# CTest ExportGltf.KhronosValidatorFindsNoErrorsInTheShippedPrograms:
#   validate_shipped.sh PHIGS SOURCE_DIR WORK_DIR
# exports every program in structures/ that draws something, and unfolding_cases.phs (shear,
# projection, SET GLOBAL, inherited colours), as .gltf and as .glb with 2 s of its animation, and validates
# them all with the Khronos glTF validator (tests/export/node, one Node process). Exit 77
# (skipped) only when node or the validator's node_modules are missing: .ci/setup installs them.
set -euo pipefail
phigs=$1 source=$2 work=$3
node_dir=$source/tests/export/node
if ! command -v node > /dev/null; then
  echo "SKIPPED: node is not installed (Debian package nodejs; .ci/setup installs it)"; exit 77
fi
if [[ ! -d $node_dir/node_modules/gltf-validator ]]; then
  echo "SKIPPED: $node_dir/node_modules is missing: run 'npm ci' there (.ci/setup does)"; exit 77
fi
rm -rf "$work" && mkdir -p "$work"
files=()
for program in "$source"/structures/*.phs "$source"/tests/export/unfolding_cases.phs; do
  name=$(basename "$program" .phs)
  # --symbolic: example 19.1's undefined matrices are the identity (it then draws nothing).
  "$phigs" export --symbolic "$program" -o "$work/$name.gltf" > /dev/null 2> "$work/$name.err"
  if grep -q "draws nothing" "$work/$name.err"; then
    echo "$name: draws nothing, not validated"; continue
  fi
  # The .glb with 2 s of the animation as channels (also for sensors that loop).
  "$phigs" export --symbolic --duration 2 --fps 10 "$program" -o "$work/$name.glb" > /dev/null 2>&1
  files+=("$work/$name.gltf" "$work/$name.glb")
done
(( ${#files[@]} >= 18 )) || { echo "only ${#files[@]} files exported"; exit 1; }
node "$node_dir/validate.mjs" "${files[@]}"
