#!/usr/bin/env bash
# The light tree against power sampling: the path integrator with and without
# --light-tree, side by side in one run, at equal spp, on scenes/colonnade.glb
# (or --scene/--path, e.g. the many-light hall of `scene_tools.py manylights`).
# Each side renders twice with different seeds; half the relative MSE between
# its two renders is its own relative MSE (both are unbiased), so no reference
# frame is needed. Time is the process's user + system CPU seconds less those of
# a tiny render of the same scene (load and BVH build), so that other work on a
# shared machine slows both sides' wall clocks without moving the figure. Error
# at equal time is the ratio of the efficiencies 1 / (CPU seconds x relMSE).
#
#   bench/light_tree_colonnade.sh [--build DIR] [--resolution WxH] [--spp N] [--frames "0 144"] [--threads N]
#                                 [--scene FILE.glb --path FILE.json | --many-lights N] [--work DIR] [-- render options]
# --many-lights N writes the hall of N panels (scene_tools.py manylights) and a still
# view of it into the work folder and renders it with a black environment.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
source "$here/common.sh"
resolution=1280x720
spp=8
frames="0 144"
threads=2
work=/tmp/camanim-bench/light-tree
scene="$bench_root/scenes/colonnade.glb"
path="$bench_root/paths/flythrough.json"
many_lights=""
parse_options "build resolution spp frames threads scene path many_lights work" '2,15p' "$@"
extra=("${passthrough[@]}")
/usr/bin/python3 -c 'import numpy, OpenImageIO' 2>/dev/null || need_package python3-openimageio python3-openimageio
camanim="$build/src/app/camanim"
[[ -x "$camanim" ]] || { echo "light_tree_colonnade.sh: build $camanim first" >&2; exit 2; }
mkdir -p "$work"
if [[ -n "$many_lights" ]]; then
  scene="$work/many_lights_$many_lights.gltf"
  path="$work/many_lights_view.json"
  /usr/bin/python3 "$here/scene_tools.py" manylights "$scene" "$many_lights" >/dev/null
  /usr/bin/python3 "$here/scene_tools.py" path 0 1.7 -19 0 0.6 0 60 1280 720 "$path"
  frames=0
  extra=(--environment constant --environment-color 0,0,0 "${extra[@]}")
fi

cpu_seconds() {  # out frame seed resolution spp [render options...] -> user + system CPU seconds
  local out=$1 frame=$2 seed=$3 res=$4 samples=$5 log="$work/time.log"
  shift 5
  /usr/bin/time -f '%U %S' -o "$log" "$camanim" render "$scene" "$path" -o "${out}_####.exr" \
    --frames "$frame" --integrator path --spp "$samples" --resolution "$res" --threads "$threads" \
    --seed "$seed" --overwrite "${extra[@]}" "$@" >"$work/render.log" 2>&1 || { tail -5 "$work/render.log" >&2; exit 3; }
  awk '{ print $1 + $2 }' "$log"
}

first=${frames%% *}
fixed_tree=$(cpu_seconds "$work/fixed_tree" "$first" 1 16x9 1 --light-tree)
fixed_power=$(cpu_seconds "$work/fixed_power" "$first" 1 16x9 1)
echo "$(basename "$scene"), frames $frames, ${resolution}, $spp spp, $threads threads, ${extra[*]:-default options}"
echo "load      $(uptime | sed 's/.*load average/load average/')"
echo "set-up CPU s (subtracted): tree $fixed_tree, power $fixed_power"
echo "| frame | tree CPU s | power CPU s | tree relMSE | power relMSE | time ratio (tree / power) | error ratio at equal spp (power / tree) | error ratio at equal time (power / tree) |"
echo "|---|---|---|---|---|---|---|---|"
for frame in $frames; do
  f=$(printf '%04d' "$frame")
  # Interleaved, so that a change in the machine's load hits both sides alike.
  t1=$(cpu_seconds "$work/tree_a" "$frame" 1 "$resolution" "$spp" --light-tree)
  p1=$(cpu_seconds "$work/power_a" "$frame" 1 "$resolution" "$spp")
  t2=$(cpu_seconds "$work/tree_b" "$frame" 2 "$resolution" "$spp" --light-tree)
  p2=$(cpu_seconds "$work/power_b" "$frame" 2 "$resolution" "$spp")
  read -r tree_err power_err < <(/usr/bin/python3 "$here/scene_tools.py" seedmse "$work/tree_a_$f.exr" "$work/tree_b_$f.exr" \
                                   "$work/power_a_$f.exr" "$work/power_b_$f.exr")
  awk -v f="$frame" -v t1="$t1" -v t2="$t2" -v p1="$p1" -v p2="$p2" -v ft="$fixed_tree" -v fp="$fixed_power" \
      -v te="$tree_err" -v pe="$power_err" 'BEGIN{
    t = (t1 + t2) / 2 - ft; p = (p1 + p2) / 2 - fp
    printf "| %s | %.1f | %.1f | %.5f | %.5f | %.2f | %.2fx | %.2fx |\n", f, t, p, te, pe, t / p, pe / te, (p * pe) / (t * te) }'
done
echo "load after: $(uptime | sed 's/.*load average/load average/')"
