#!/usr/bin/env bash
# The README's first command: installs what is missing, builds camanim and
# renders the default fly-through (scenes/colonnade.glb along paths/flythrough.json)
# to out/flythrough/frame_####.png with the fast preview integrator; frames that are
# already up to date are kept. Extra arguments go to `camanim render`, e.g.
# `--integrator path --spp 64` for the final path-traced version.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" >/dev/null
build_dir="${CAMANIM_BUILD_DIR:-$root/build}"
cd "$root"
"$build_dir/src/app/camanim" render scenes/colonnade.glb paths/flythrough.json \
  -o out/flythrough/frame_####.png --integrator preview --skip-existing "$@"
