#!/usr/bin/env bash
# The 240x135 figures of docs/denoise.md ("Bandwidth selection, second pass, sparse
# window"): frames CENTRE-4..CENTRE+4 at 16 spp with the denoise AOVs, CENTRE at 128
# and 512 spp, and a 4096-spp reference made as the mean of sixteen 256-spp renders
# (seeds 13-28; each can be stopped and resumed, --skip-existing), then the default
# filter spatially and with --temporal 4, and the filter before (one bandwidth, one
# pass, full window). Not a test; about an hour on two shared cores.
#   bench/denoise_small.sh [BUILD_DIR] [OUT_DIR]    (SCENE, PATH_FILE, CENTRE as in denoise_measure.sh)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/out/denoise-small}"
camanim="$build/src/app/camanim"
quality="$build/bench/denoise_quality"
scene="${SCENE:-$root/scenes/colonnade.glb}"
path="${PATH_FILE:-$root/paths/flythrough.json}"
centre="${CENTRE:-124}"
f=$(printf %04d "$centre")
render() { nice -n 19 "$camanim" render "$scene" "$path" --resolution 240x135 --integrator path --skip-existing -q "$@"; }
render -o "$out/s16/frame_####.exr" --frames "$((centre - 4))-$((centre + 4))" --spp 16 --aov denoise
render -o "$out/s128/frame_####.exr" --frames "$centre" --spp 128 --seed 11
render -o "$out/s512/frame_####.exr" --frames "$centre" --spp 512 --seed 12
parts=()
for seed in $(seq 13 28); do
  render -o "$out/ref_$seed/frame_####.exr" --frames "$centre" --spp 256 --seed "$seed" --aov denoise
  parts+=("$out/ref_$seed/frame_$f.exr")
  [[ ${#parts[@]} -gt 1 ]] && parts+=(--add)
done
mkdir -p "$out/ref"
nice -n 19 oiiotool "${parts[@]}" --mulc 0.0625 -d float -o "$out/ref/frame_$f.exr"
denoise() {
  local name="$1"
  shift
  /usr/bin/time -f "denoise $name: %U s user" nice -n 19 "$camanim" denoise "$out/s16/frame_####.exr" \
      -o "$out/$name/frame_####.exr" --frames "$centre" --bits 32 --overwrite -q "$@"
}
denoise before --nfor-wide-bandwidth 0 --nfor-passes 1 --nfor-stride 1
denoise nfor
denoise nfor_t4 --temporal 4
denoise atrous --filter atrous
"$quality" error "$out/ref/frame_$f.exr" "$out/s16/frame_$f.exr" "$out/s128/frame_$f.exr" "$out/s512/frame_$f.exr" \
    "$out/before/frame_$f.exr" "$out/nfor/frame_$f.exr" "$out/nfor_t4/frame_$f.exr" "$out/atrous/frame_$f.exr"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
