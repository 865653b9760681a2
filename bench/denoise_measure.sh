#!/usr/bin/env bash
# The figures of docs/denoise.md: renders frames of a shot at 16, 128 and 512 spp
# and a high-spp reference (each with its own seed, so no render shares samples
# with the reference), denoises the 16-spp frames with each filter, spatially and
# temporally, and prints relative MSE. Slow (an hour or more on two cores); not a test.
#   bench/denoise_measure.sh [BUILD_DIR] [OUT_DIR]
# Environment: SCENE, PATH_FILE, RESOLUTION (480x270), CENTRE (124), REFERENCE_SPP
# (1024), FLICKER=1 to also render reference frames CENTRE +- 1 and print flicker.
# The engine: SCENE=/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
#   PATH_FILE=bench/engine_orbit.json CENTRE=48
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/out/denoise-bench}"
camanim="$build/src/app/camanim"
quality="$build/bench/denoise_quality"
scene="${SCENE:-$root/scenes/colonnade.glb}"
path="${PATH_FILE:-$root/paths/flythrough.json}"
resolution="${RESOLUTION:-480x270}"
centre="${CENTRE:-124}"
reference_spp="${REFERENCE_SPP:-1024}"
first=$((centre - 4)) last=$((centre + 4))
render() { nice "$camanim" render "$scene" "$path" --resolution "$resolution" --integrator path --skip-existing "$@"; }

render -o "$out/s16/frame_####.exr" --frames "$first-$last" --spp 16 --aov denoise
render -o "$out/s128/frame_####.exr" --frames "$centre" --spp 128 --seed 11
render -o "$out/s512/frame_####.exr" --frames "$centre" --spp 512 --seed 12
reference_frames="$centre"
if [[ "${FLICKER:-0}" == 1 ]]; then reference_frames="$((centre - 1))-$((centre + 1))"; fi
render -o "$out/ref/frame_####.exr" --frames "$reference_frames" --spp "$reference_spp" --seed 13 --aov denoise
denoise() {
  local name="$1"
  shift
  /usr/bin/time -f "denoise $name: %e s" nice "$camanim" denoise "$out/s16/frame_####.exr" -o "$out/$name/frame_####.exr" \
      --frames "$centre" --bits 32 --overwrite "$@"
}
denoise atrous --filter atrous
denoise nfor --filter nfor
denoise atrous_t4 --filter atrous --temporal 4
denoise nfor_t4 --filter nfor --temporal 4
f=$(printf %04d "$centre")
"$quality" error "$out/ref/frame_$f.exr" "$out/s16/frame_$f.exr" "$out/s128/frame_$f.exr" "$out/s512/frame_$f.exr" \
    "$out/atrous/frame_$f.exr" "$out/nfor/frame_$f.exr" "$out/atrous_t4/frame_$f.exr" "$out/nfor_t4/frame_$f.exr"
"$quality" split "$out/s16/frame_$f.exr"
if [[ "${FLICKER:-0}" == 1 ]]; then
  denoise nfor_t4_seq --filter nfor --temporal 4 --frames "$((centre - 1))-$((centre + 1))"
  for sequence in ref s16 nfor_t4_seq; do
    "$quality" flicker "$out/$sequence/frame_####.exr" "$((centre - 1))" "$((centre + 1))" --features "$out/ref/frame_####.exr"
  done
fi
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
