#!/usr/bin/env bash
# Primary-ray speed: Embree's tutorial viewer (--shader eyelight) against camanim's
# eyelight integrator on 2CylinderEngine.glb, same triangles, camera, size and threads.
# Both sides run back to back in each of --repeats rounds; the best round of each counts.
#
# Then the same camera through the whole render job (`camanim render`'s code: write,
# metadata, set-up) over --sequence-frames frames as PNG and EXR: the share outside
# render_frame and the job's own ratio to the viewer.
#
#   bench/compare_embree_viewer.sh [--build DIR] [--resolution WxH] [--threads N]
#                                  [--warmup W] [--frames N] [--repeats R] [--work DIR]
#                                  [--sequence-frames N] [--formats "png exr"]
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
source "$here/common.sh"
resolution=1280x720
threads=2
warmup=4
frames=16
repeats=3
sequence_frames=24
formats="png exr"

parse_options "build resolution threads warmup frames repeats work sequence_frames formats" '2,12p' "$@"
width="${resolution%x*}"
height="${resolution#*x}"

need_package assimp assimp-utils
need_package oiiotool openimageio-tools
if ! dpkg -s embree-tools >/dev/null 2>&1; then need_package embree_viewer_missing embree-tools; fi
viewer="$(dpkg -L embree-tools | grep -E '/bin/(embree_)?viewer$' | head -1)"
[[ -x "$viewer" ]] || { echo "compare_embree_viewer.sh: no viewer in embree-tools" >&2; exit 2; }
benchmark="$build/bench/camanim_benchmark"
camanim="$build/src/app/camanim"
for binary in "$benchmark" "$camanim"; do
  [[ -x "$binary" ]] || { echo "compare_embree_viewer.sh: build $binary first (bench/README.md)" >&2; exit 2; }
done

mkdir -p "$work"
obj="$work/2CylinderEngine.obj"
# assimp's OBJ exporter bakes every node's world transform into the vertices and
# writes one copy per instance, so the OBJ holds the triangles camanim traces.
[[ -s "$obj" ]] || assimp export "$model" "$obj" >/dev/null
obj_triangles=$(grep -c '^f ' "$obj")
camanim_triangles=$("$camanim" info "$model" | sed -n 's/^triangles: [0-9]* unique, \([0-9]*\) instanced$/\1/p')
obj_bounds=$(awk '/^v /{for(i=2;i<=4;i++){if(!(i in lo)||$i<lo[i])lo[i]=$i;if(!(i in hi)||$i>hi[i])hi[i]=$i}}
  END{printf "(%.2f, %.2f, %.2f) - (%.2f, %.2f, %.2f)", lo[2],lo[3],lo[4],hi[2],hi[3],hi[4]}' "$obj")
echo "model     $model"
echo "triangles obj $obj_triangles, camanim $camanim_triangles (instanced); obj bounds $obj_bounds"
[[ "$obj_triangles" == "$camanim_triangles" ]] || { echo "compare_embree_viewer.sh: the OBJ's triangles differ" >&2; exit 1; }
echo "camera    position ${position[*]}, look-at ${look_at[*]}, vfov $vfov (vertical), ${width}x${height}, $threads threads"
echo "frames    $warmup warm-up + $frames timed per run, $repeats rounds; load: $(uptime | sed 's/.*load average/load average/')"

viewer_args=(-i "$obj" --vp "${position[@]}" --vi "${look_at[@]}" --vu 0 1 0 --fov "$vfov" --righthanded
             --size "$width" "$height" --threads "$threads" --shader eyelight)
ratios=()
best_viewer=0; best_viewer_frame=0; best_camanim=0; best_camanim_frame=0
max() { awk -v a="$1" -v b="$2" 'BEGIN{print (a > b) ? a : b}'; }
for round in $(seq 1 "$repeats"); do
  viewer_out=$("$viewer" "${viewer_args[@]}" --benchmark "$warmup" "$frames" 2>&1)
  v_avg=$(sed -n 's/^BENCHMARK_RENDER_MRAYPS_AVG \([0-9.]*\)$/\1/p' <<<"$viewer_out")
  v_max=$(sed -n 's/^BENCHMARK_RENDER_MRAYPS_MAX \([0-9.]*\)$/\1/p' <<<"$viewer_out")
  camanim_out=$("$benchmark" eyelight "$model" --position "${position[@]}" --look-at "${look_at[@]}" --vfov "$vfov" \
                --resolution "$resolution" --threads "$threads" --warmup "$warmup" --frames "$frames")
  c_line=$(grep '^EYELIGHT_MRAYS_PER_S' <<<"$camanim_out")
  c_mean=$(awk '{print $5}' <<<"$c_line")
  c_best=$(awk '{print $3}' <<<"$c_line")
  round_ratio=$(awk -v c="$c_mean" -v v="$v_avg" 'BEGIN{printf "%.2f", c / v}')
  ratios+=("$round_ratio")
  printf 'round %d   embree viewer %7.2f Mrays/s mean (best frame %7.2f)   camanim %7.2f Mrays/s mean (best frame %7.2f)   ratio %s\n' \
         "$round" "$v_avg" "$v_max" "$c_mean" "$c_best" "$round_ratio"
  best_viewer=$(max "$best_viewer" "$v_avg"); best_viewer_frame=$(max "$best_viewer_frame" "$v_max")
  best_camanim=$(max "$best_camanim" "$c_mean"); best_camanim_frame=$(max "$best_camanim_frame" "$c_best")
done
ratio=$(awk -v c="$best_camanim" -v v="$best_viewer" 'BEGIN{printf "%.2f", c / v}')
ratio_frame=$(awk -v c="$best_camanim_frame" -v v="$best_viewer_frame" 'BEGIN{printf "%.2f", c / v}')
verdict=$(awk -v r="$ratio" 'BEGIN{print (r >= 1.5) ? "met" : "MISSED"}')
echo "best      embree viewer $best_viewer Mrays/s, camanim $best_camanim Mrays/s (means of $frames frames)"
median_ratio=$(printf '%s\n' "${ratios[@]}" | sort -g | awk '{v[NR]=$1} END{print v[int((NR+1)/2)]}')
echo "RATIO camanim/embree_viewer $ratio (best of each); per round ${ratios[*]} (median $median_ratio); best single frames $ratio_frame; target >= 1.5: $verdict"

# The render job over a sequence: the same camera (bench/engine_camera.json, its fps
# raised to give the frames), frames written to $work/sequence. Kernel-alone and job
# passes alternate in each round; shares and Mrays/s are medians and bests of the rounds.
for format in $formats; do
  for fast in "" "--fast-encode"; do
    [[ -n "$fast" && "$format" != png ]] && continue
    sequence_out=$("$benchmark" sequence --scene "$model" --path "$here/engine_camera.json" --integrator eyelight \
                   --resolution "$resolution" --threads "$threads" --frames "$sequence_frames" --format "$format" \
                   --rounds "$repeats" --output-dir "$work/sequence" $fast)
    read -r share_run share_kernel job_mrays kernel_mrays < <(sed -n 's/^SEQUENCE_SHARE //p' <<<"$sequence_out")
    job_ratio=$(awk -v c="$job_mrays" -v v="$best_viewer" 'BEGIN{printf "%.2f", c / v}')
    kernel_ratio=$(awk -v c="$kernel_mrays" -v v="$best_viewer" 'BEGIN{printf "%.2f", c / v}')
    printf 'job       %s%s, %d frames: outside render_frame %s%% (in the run), %s%% (against render_frame alone); camanim render %s Mrays/s = %sx the viewer, render_frame alone %s Mrays/s = %sx\n' \
           "$format" "${fast:+ $fast}" "$sequence_frames" "$share_run" "$share_kernel" "$job_mrays" "$job_ratio" "$kernel_mrays" "$kernel_ratio"
  done
done
echo "load after: $(uptime | sed 's/.*load average/load average/')"

# One image from each, to check by eye that they show the same view.
"$viewer" "${viewer_args[@]}" -o "$work/viewer_eyelight.ppm" >/dev/null 2>&1
oiiotool "$work/viewer_eyelight.ppm" -o "$work/viewer_eyelight.png"
"$camanim" render "$model" "$here/engine_camera.json" -o "$work/camanim_eyelight_####.png" --frames 0 \
  --integrator eyelight --resolution "$resolution" --threads "$threads" --tonemap none --overwrite >/dev/null 2>&1
echo "images    $work/viewer_eyelight.png $work/camanim_eyelight_0000.png"
