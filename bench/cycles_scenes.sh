#!/usr/bin/env bash
# camanim's path integrator against Blender 3.4 Cycles (CPU), side by side in one
# run, on third-party glTF scenes from Debian's assimp test models (the engine,
# the milk truck converted from glTF 1 here, the Khronos clear-coat spheres) and
# scenes/colonnade.glb (its own lights). Per scene and as geometric means:
#   - seconds per frame at equal spp and bounces;
#   - relative MSE against each renderer's own high-spp reference;
#   - efficiency 1 / (seconds x relMSE), and its ratio;
#   - with adaptive sampling on both sides (denoising off), the seconds each needs
#     to reach the error Cycles has at --spp without it: each renderer runs a sweep
#     of noise thresholds, and the time at the target error is interpolated
#     log-log between the two sweep points around it ('~' marks an extrapolation).
#     Both take the same first samples per pixel: --min-spp (default camanim's
#     automatic choice, the power of two >= 4 whose square reaches --max-spp) is
#     given to camanim and as Cycles' adaptive_min_samples (not left to each
#     renderer's own automatic rule).
#
#   bench/cycles_scenes.sh [--build DIR] [--resolution WxH] [--spp N] [--reference-spp N] [--bounces N]
#                          [--threads N] [--thresholds "T1 T2 ..."] [--max-spp N] [--min-spp N]
#                          [--scenes "a b"] [--work DIR]
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
source "$here/common.sh"
resolution=320x180
spp=16
reference_spp=512
bounces=4
threads=2
thresholds="0.5 0.25 0.1 0.05"
max_spp=256
min_spp=0  # 0: camanim's automatic choice for --max-spp, computed below
scenes="engine truck clearcoat colonnade"
work=/tmp/camanim-bench/scenes

parse_options "build resolution spp reference_spp bounces threads thresholds max_spp min_spp scenes work" '2,20p' "$@"
if [[ "$min_spp" -le 0 ]]; then  # render_settings.cpp, adaptive_min_spp
  min_spp=4
  while (( min_spp * min_spp < max_spp )); do min_spp=$((min_spp * 2)); done
  (( min_spp > max_spp )) && min_spp=$max_spp
fi
width="${resolution%x*}"
height="${resolution#*x}"

need_package blender blender
need_package assimp assimp-utils
/usr/bin/python3 -c 'import numpy, OpenImageIO' 2>/dev/null || need_package python3-openimageio python3-openimageio
camanim="$build/src/app/camanim"
[[ -x "$camanim" ]] || { echo "cycles_scenes.sh: build $camanim first (bench/README.md)" >&2; exit 2; }
tools() { /usr/bin/python3 "$here/scene_tools.py" "$@"; }
mkdir -p "$work"

# name -> model, world strength, keep the file's lights (camera: fixed, or framed from the bounds)
scene_setup() {
  keep_lights=0; world=1; camera=""
  case "$1" in
    engine) model=/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
            camera="${position[*]} ${look_at[*]}" ;;
    truck) model="$work/CesiumMilkTruck.glb"  # glTF 1 in Debian: converted for this run only
           # (the converted file refers to its texture by name: it goes alongside)
           cp /usr/share/assimp/models/glTF/CesiumMilkTruck/*.png "$work/"
           [[ -f "$model" ]] || assimp export /usr/share/assimp/models/glTF/CesiumMilkTruck/CesiumMilkTruck.gltf \
                                   "$model" -fglb2 >/dev/null ;;
    clearcoat) model=/usr/share/assimp/models/glTF2/ClearCoat-glTF/ClearCoatTest.gltf ;;
    colonnade) model="$bench_root/scenes/colonnade.glb"; keep_lights=1; world=0.2
               camera="0 1.7 17.5 0 2.22 7.51" ;;
    *) echo "cycles_scenes.sh: unknown scene $1" >&2; exit 2 ;;
  esac
  vfov=$([[ "$1" == colonnade ]] && echo 50 || echo 30)
  [[ -n "$camera" ]] || camera="$(tools camera "$model")"
}

camanim_render() {  # out spp [adaptive threshold]
  local extra=()
  [[ $# -ge 3 ]] && extra=(--adaptive --noise-threshold "$3" --min-spp "$min_spp")
  local out
  out=$("$camanim" render "$model" "$work/camera.json" -o "$1_####.exr" --frames 0 --integrator path \
        --spp "$2" --max-bounces "$bounces" --environment constant --environment-color "$world,$world,$world" \
        --no-default-sun --clamp 0 --resolution "$resolution" --threads "$threads" --overwrite "${extra[@]}" 2>&1) \
    || { echo "$out" | tail -5 >&2; echo "cycles_scenes.sh: camanim failed on $model" >&2; exit 3; }
  sed -n 's/.*(\([0-9.]*\) s\/frame.*/\1/p' <<<"$out" | tail -1
}

echo "settings  ${width}x${height}, $spp spp (references $reference_spp), $bounces bounces, no clamping, no denoising, $threads threads"
echo "adaptive  thresholds $thresholds, at most $max_spp spp, at least $min_spp spp on both sides; target error: Cycles' at $spp spp"
echo "load      $(uptime | sed 's/.*load average/load average/')"
results="$work/results.txt"
: >"$results"
for name in $scenes; do
  scene_setup "$name"
  read -r px py pz tx ty tz <<<"$camera"
  tools path "$px" "$py" "$pz" "$tx" "$ty" "$tz" "$vfov" "$width" "$height" "$work/camera.json"
  dir="$work/$name"; mkdir -p "$dir"
  jobs=("reference:$reference_spp:0" "equal:$spp:0")
  for t in $thresholds; do jobs+=("adaptive_$t:$max_spp:$t:$min_spp"); done
  cycles_out=$(blender -b --factory-startup --python "$here/cycles_scenes.py" -- "$model" "$dir" "$width" "$height" \
               "$bounces" "$threads" "$px" "$py" "$pz" "$tx" "$ty" "$tz" "$vfov" "$world" "$keep_lights" "${jobs[@]}" 2>&1) \
    || { echo "$cycles_out" | tail -20 >&2; echo "cycles_scenes.sh: Blender failed on $model" >&2; exit 3; }
  # Cycles syncs the scene and builds its BVH in every render; camanim once per run
  # (outside its s/frame). Fit t(spp) = fixed + spp x per_sample through the 1-spp and
  # equal-spp renders and leave the fixed part out of every Cycles time.
  one=$(sed -n 's/^CYCLES_ONE_SAMPLE \([0-9.]*\)$/\1/p' <<<"$cycles_out")
  raw_equal=$(sed -n "s/^CYCLES_JOB equal \([0-9.]*\)$/\1/p" <<<"$cycles_out")
  fixed=$(awk -v a="$one" -v b="$raw_equal" -v n="$spp" 'BEGIN{f = a - (b - a) / (n - 1); printf "%.4f", (f > 0 ? f : 0)}')
  cycles_seconds() {
    sed -n "s/^CYCLES_JOB $1 \([0-9.]*\)$/\1/p" <<<"$cycles_out" | awk -v f="$fixed" '{printf "%.4f", $1 - f}'
  }

  camanim_render "$dir/camanim_reference" "$reference_spp" >/dev/null
  ca_equal=$(camanim_render "$dir/camanim_equal" "$spp")
  cy_equal=$(cycles_seconds equal)
  ca_err=$(tools relmse "$dir/camanim_equal_0000.exr" "$dir/camanim_reference_0000.exr")
  cy_err=$(tools relmse "$dir/equal.exr" "$dir/reference.exr")
  ca_sweep=""; cy_sweep=""
  for t in $thresholds; do
    seconds=$(camanim_render "$dir/camanim_adaptive_$t" "$max_spp" "$t")
    ca_sweep+=" $seconds:$(tools relmse "$dir/camanim_adaptive_${t}_0000.exr" "$dir/camanim_reference_0000.exr")"
    cy_sweep+=" $(cycles_seconds "adaptive_$t"):$(tools relmse "$dir/adaptive_$t.exr" "$dir/reference.exr")"
  done
  echo "$name $ca_equal $cy_equal $ca_err $cy_err |$ca_sweep |$cy_sweep" >>"$results"
  echo "done      $name: Cycles' fixed cost per render $fixed s (left out), load $(cut -d' ' -f1-3 /proc/loadavg)" >&2
done

awk -v target_label="$spp" '
  function lerp_time(sweep, target,    n, i, pts, t, e, best, lo, hi, a, b, s) {
    n = split(sweep, pts, " ")
    for (i = 1; i <= n; ++i) { split(pts[i], s, ":"); t[i] = log(s[1]); e[i] = log(s[2]) }
    # sort by error, descending (fewer samples first)
    for (a = 1; a <= n; ++a) for (b = a + 1; b <= n; ++b) if (e[b] > e[a]) { x = e[a]; e[a] = e[b]; e[b] = x; x = t[a]; t[a] = t[b]; t[b] = x }
    lg = log(target); mark = ""
    lo = 1; for (i = 1; i < n; ++i) if (e[i] >= lg && e[i + 1] <= lg) { lo = i; break }
    if (lg > e[1]) { lo = 1; mark = "~" } else if (lg < e[n]) { lo = n - 1; mark = "~" }
    hi = lo + 1
    if (e[hi] == e[lo]) return sprintf("%s%.3f", mark, exp(t[lo]))
    return sprintf("%s%.3f", mark, exp(t[lo] + (lg - e[lo]) * (t[hi] - t[lo]) / (e[hi] - e[lo])))
  }
  {
    split($0, part, "|"); split(part[1], f, " ")
    name = f[1]; ca = f[2]; cy = f[3]; cae = f[4]; cye = f[5]
    speed = cy / ca; eff = (1 / (ca * cae)) / (1 / (cy * cye))
    cat = lerp_time(part[2], cye); cyt = lerp_time(part[3], cye)
    ca_t = cat; cy_t = cyt; gsub("~", "", ca_t); gsub("~", "", cy_t)
    adaptive = cy_t / ca_t
    printf "| %s | %.3f | %.3f | %.2fx | %.5f | %.5f | %.3g | %.3g | %.2fx | %s | %s | %.2fx |\n", name, ca, cy, speed, cae, cye,
           1 / (ca * cae), 1 / (cy * cye), eff, cat, cyt, adaptive
    if (name != "colonnade") { ls += log(speed); le += log(eff); la += log(adaptive); n3++ }
    as += log(speed); ae += log(eff); aa += log(adaptive); n4++
  }
  BEGIN {
    print "| scene | camanim s/frame | Cycles s/frame | speed ratio | camanim relMSE | Cycles relMSE | camanim efficiency | Cycles efficiency | efficiency ratio | camanim s to target (adaptive) | Cycles s to target (adaptive) | adaptive ratio |"
    print "|---|---|---|---|---|---|---|---|---|---|---|---|"
  }
  END {
    if (n3) printf "| geometric mean, third-party scenes | | | %.2fx | | | | | %.2fx | | | %.2fx |\n", exp(ls / n3), exp(le / n3), exp(la / n3)
    if (n4) printf "| geometric mean, all scenes | | | %.2fx | | | | | %.2fx | | | %.2fx |\n", exp(as / n4), exp(ae / n4), exp(aa / n4)
  }' "$results"
echo "(ratios are camanim's advantage: Cycles' seconds / camanim's, camanim's efficiency / Cycles')"
echo "sweeps    $results (seconds:relMSE per threshold, camanim | Cycles)"
echo "load after: $(uptime | sed 's/.*load average/load average/')"
echo "images    $work/<scene>/ (camanim_*.exr and Cycles' *.exr)"
