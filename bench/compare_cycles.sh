#!/usr/bin/env bash
# Path-tracing speed: Blender 3.4 Cycles (CPU) against camanim's path integrator on
# 2CylinderEngine.glb: same camera, 16 spp, 4 bounces, white world, no sun,
# no adaptive sampling, no denoising, 2 threads. Camera samples per second
# (W*H*spp / render seconds) of both, best of --repeats back-to-back rounds.
#
#   bench/compare_cycles.sh [--build DIR] [--resolution WxH] [--spp N] [--threads N] [--repeats R] [--work DIR]
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
source "$here/common.sh"
resolution=640x360
spp=16
bounces=4
threads=2
repeats=3

parse_options "build resolution spp threads repeats work" '2,8p' "$@"
width="${resolution%x*}"
height="${resolution#*x}"

need_package blender blender
camanim="$build/src/app/camanim"
[[ -x "$camanim" ]] || { echo "compare_cycles.sh: build $camanim first (bench/README.md)" >&2; exit 2; }
mkdir -p "$work"

echo "model     $model"
echo "settings  ${width}x${height}, $spp spp, $bounces bounces, white world, no sun, $threads threads, $repeats rounds"
echo "camera    position ${position[*]}, look-at ${look_at[*]}, vfov $vfov (vertical)"
echo "load      $(uptime | sed 's/.*load average/load average/')"

ratios=()
best_cycles=1e30; best_camanim=1e30
min() { awk -v a="$1" -v b="$2" 'BEGIN{print (a < b) ? a : b}'; }
for round in $(seq 1 "$repeats"); do
  cycles_out=$(blender -b --factory-startup --python "$here/cycles_render.py" -- "$model" "$work/cycles_path.png" \
               "$width" "$height" "$spp" "$bounces" "$threads" "${position[@]}" "${look_at[@]}" "$vfov" 2>&1)
  cycles_s=$(sed -n 's/^CYCLES_RENDER_SECONDS \([0-9.]*\)$/\1/p' <<<"$cycles_out")
  [[ -n "$cycles_s" ]] || { echo "$cycles_out" | tail -20 >&2; echo "compare_cycles.sh: Blender failed" >&2; exit 3; }
  camanim_out=$("$camanim" render "$model" "$here/engine_camera.json" -o "$work/camanim_path_####.png" --frames 0 \
                --integrator path --spp "$spp" --max-bounces "$bounces" --environment constant --no-default-sun \
                --resolution "$resolution" --threads "$threads" --tonemap none --overwrite 2>&1)
  camanim_s=$(sed -n 's/.*(\([0-9.]*\) s\/frame.*/\1/p' <<<"$camanim_out" | tail -1)
  round_ratio=$(awk -v c="$cycles_s" -v a="$camanim_s" 'BEGIN{printf "%.2f", c / a}')
  ratios+=("$round_ratio")
  printf 'round %d   cycles %7.3f s   camanim %7.3f s per frame   ratio %s\n' "$round" "$cycles_s" "$camanim_s" "$round_ratio"
  best_cycles=$(min "$best_cycles" "$cycles_s"); best_camanim=$(min "$best_camanim" "$camanim_s")
done
samples=$((width * height * spp))
awk -v n="$samples" -v c="$best_cycles" -v a="$best_camanim" 'BEGIN{
  printf "best      cycles %.3f s = %.3f Msamples/s   camanim %.3f s = %.3f Msamples/s\n", c, n / c / 1e6, a, n / a / 1e6
  r = c / a
  printf "RATIO camanim/cycles %.2f; target >= 2: %s\n", r, (r >= 2) ? "met" : "MISSED" }'
echo "per-round ratios ${ratios[*]}"
echo "load after: $(uptime | sed 's/.*load average/load average/')"
echo "images    $work/cycles_path.png $work/camanim_path_0000.png"
