#!/usr/bin/env bash
# Exports the default fly-through into a copy of the colonnade, renders one
# frame with camanim (eyelight, alpha) and one through the exported camera in
# Blender (Workbench), and compares the silhouettes (IoU >= 0.99). Exit 77
# (skipped) when Blender is missing, unless CI is set.
# Usage: blender_check.sh CAMANIM SOURCE_DIR WORK_DIR
set -euo pipefail
camanim=$1 source_dir=$2 work=$3
if ! command -v blender >/dev/null; then
  echo "blender not installed (Debian package blender)"
  if [[ -n "${CI:-}" ]]; then exit 1; fi
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
frame=60
"$camanim" path export "$source_dir/paths/flythrough.json" --scene "$source_dir/scenes/colonnade.glb" -o "$work/colonnade_camera.glb"
"$camanim" render "$source_dir/scenes/colonnade.glb" "$source_dir/paths/flythrough.json" -o "$work/camanim_####.png" \
    --frames $frame --resolution 160x90 --integrator eyelight --aov alpha --spp 16
status=0
blender -b --factory-startup --python-exit-code 2 --python "$source_dir/tests/interchange/blender_check.py" -- \
    "$work/colonnade_camera.glb" "$work/camanim_$(printf %04d $frame).png" $frame 24 160 90 > "$work/blender.log" 2>&1 || status=$?
grep -E "^blender_check:" "$work/blender.log" || tail -20 "$work/blender.log"
exit $status
