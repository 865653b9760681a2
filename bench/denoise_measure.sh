#!/usr/bin/env bash
# The figures of docs/denoise.md: renders frames of the default fly-through at
# 16, 128 and 512 spp and a high-spp reference, denoises the 16-spp frames
# spatially and temporally, and prints relative MSE and flicker. Slow (tens of
# minutes on two cores); not a test.
#   bench/denoise_measure.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/out/denoise-bench}"
camanim="$build/src/app/camanim"
quality="$build/bench/denoise_quality"
scene="${SCENE:-$root/scenes/colonnade.glb}"
path="${PATH_FILE:-$root/paths/flythrough.json}"
resolution="${RESOLUTION:-160x90}"
centre="${CENTRE:-124}"
reference_spp="${REFERENCE_SPP:-1024}"
first=$((centre - 4)) last=$((centre + 4))
render() { nice "$camanim" render "$scene" "$path" --resolution "$resolution" --integrator path --overwrite "$@"; }

render -o "$out/s16/frame_####.exr" --frames "$first-$last" --spp 16 --aov denoise
render -o "$out/s128/frame_####.exr" --frames "$centre" --spp 128
render -o "$out/s512/frame_####.exr" --frames "$centre" --spp 512
render -o "$out/ref/frame_####.exr" --frames "$((centre - 1))-$((centre + 1))" --spp "$reference_spp" --aov denoise
for n in 0 4; do
  /usr/bin/time -f "denoise --temporal $n: %e s" nice "$camanim" denoise "$out/s16/frame_####.exr" -o "$out/t$n/frame_####.exr" \
      --frames "$((centre - 1))-$((centre + 1))" --temporal "$n" --bits 32 --overwrite
done
f=$(printf %04d "$centre")
"$quality" error "$out/ref/frame_$f.exr" "$out/s16/frame_$f.exr" "$out/s128/frame_$f.exr" "$out/s512/frame_$f.exr" \
    "$out/t0/frame_$f.exr" "$out/t4/frame_$f.exr"
for sequence in ref s16 t0 t4; do
  "$quality" flicker "$out/$sequence/frame_####.exr" "$((centre - 1))" "$((centre + 1))" --features "$out/ref/frame_####.exr"
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
