#!/usr/bin/env bash
# Exports cameras with `camanim path export` (a path with a vfov animation, as
# .gltf and .glb, and a copy of the colonnade with the camera added) and checks
# each with the Khronos glTF Validator: 0 errors. Exit 77 (skipped) when the
# validator is not installed, unless CI is set.
# Usage: validate_export.sh CAMANIM SOURCE_DIR WORK_DIR
set -euo pipefail
camanim=$1 source_dir=$2 work=$3
validator_dir="$source_dir/tools/validator"
if [[ ! -d "$validator_dir/node_modules/gltf-validator" ]] || ! command -v node >/dev/null; then
  echo "gltf-validator not installed (scripts/install-deps.sh --with-test-data installs it)"
  if [[ -n "${CI:-}" ]]; then exit 1; fi
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
"$camanim" path export "$source_dir/tests/cli/data/example.json" -o "$work/example.gltf"
"$camanim" path export "$source_dir/tests/cli/data/example.json" -o "$work/example.glb"
"$camanim" path export "$source_dir/paths/flythrough.json" --scene "$source_dir/scenes/colonnade.glb" -o "$work/colonnade_camera.glb"
node "$validator_dir/validate.js" "$work/example.gltf" "$work/example.glb" "$work/colonnade_camera.glb"
