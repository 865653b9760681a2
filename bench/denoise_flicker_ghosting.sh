#!/usr/bin/env bash
# Flicker and ghosting figures of docs/denoise.md ("Flicker and ghosting"), 240x135.
# Flicker: the default fly-through, frames 119-129 at 16 spp with the denoise AOVs,
# frames 123-125 at 512 spp (seed 13, with the AOVs, whose features the measure
# reprojects with); denoised 123-125 spatially and with --temporal 4; the mean
# |frame t - frame t+1 reprojected| of each sequence. Ghosting: bench/pillar_uncover.json
# (a truck past a column of the colonnade, which uncovers the wall behind it),
# frames 20-28 at 16 spp, frame 24 at 512 spp; the error of frame 24 over the pixels
# hidden in 1 (or 4) of its 8 neighbours, spatial against --temporal 4.
# Not a test; about 15 CPU minutes.   bench/denoise_flicker_ghosting.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/out}"
camanim="$build/src/app/camanim"
quality="$build/bench/denoise_quality"
scene="$root/scenes/colonnade.glb"
render() { nice -n 19 "$camanim" render "$scene" "$@" --resolution 240x135 --integrator path --skip-existing -q; }
denoise() { nice -n 19 "$camanim" denoise "$@" --bits 32 --overwrite -q; }
render "$root/paths/flythrough.json" -o "$out/s16/frame_####.exr" --frames 119-129 --spp 16 --aov denoise
render "$root/paths/flythrough.json" -o "$out/ref512/frame_####.exr" --frames 123-125 --spp 512 --seed 13 --aov denoise
denoise "$out/s16/frame_####.exr" -o "$out/fl_sp/frame_####.exr" --frames 123-125
denoise "$out/s16/frame_####.exr" -o "$out/fl_t4/frame_####.exr" --frames 123-125 --temporal 4
for sequence in ref512 s16 fl_sp fl_t4; do
  "$quality" flicker "$out/$sequence/frame_####.exr" 123 125 --features "$out/ref512/frame_####.exr"
done
pillar="$root/bench/pillar_uncover.json"
render "$pillar" -o "$out/pillar_s16/frame_####.exr" --frames 20-28 --spp 16 --aov denoise
render "$pillar" -o "$out/pillar_ref/frame_####.exr" --frames 24 --spp 512 --seed 13
denoise "$out/pillar_s16/frame_####.exr" -o "$out/pillar_sp/frame_####.exr" --frames 24
denoise "$out/pillar_s16/frame_####.exr" -o "$out/pillar_t4/frame_####.exr" --frames 24 --temporal 4
"$quality" ghosting "$out/pillar_s16/frame_####.exr" 24 4 "$out/pillar_ref/frame_0024.exr" \
    "$out/pillar_s16/frame_0024.exr" "$out/pillar_sp/frame_0024.exr" "$out/pillar_t4/frame_0024.exr"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
