#!/usr/bin/env bash
# The light tree against power sampling on scenes/colonnade.glb: the path
# integrator with and without --light-tree, side by side in one run, at equal
# spp. Each side renders twice with different seeds; half the relative MSE
# between its two renders is its own relative MSE (both are unbiased), so no
# reference frame is needed. Error at equal time is then the ratio of the
# efficiencies 1 / (seconds x relMSE).
#
#   bench/light_tree_colonnade.sh [--build DIR] [--resolution WxH] [--spp N] [--frames "0 144"] [--threads N] [--work DIR]
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
source "$here/common.sh"
resolution=1280x720
spp=8
frames="0 144"
threads=2
work=/tmp/camanim-bench/light-tree
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --resolution) resolution="$2"; shift 2 ;;
    --spp) spp="$2"; shift 2 ;;
    --frames) frames="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "light_tree_colonnade.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
/usr/bin/python3 -c 'import numpy, OpenImageIO' 2>/dev/null || need_package python3-openimageio python3-openimageio
camanim="$build/src/app/camanim"
[[ -x "$camanim" ]] || { echo "light_tree_colonnade.sh: build $camanim first" >&2; exit 2; }
mkdir -p "$work"

render() {  # out frame seed [extra...]
  local out frame=$2 seed=$3 result
  out=$1; shift 3
  result=$("$camanim" render "$bench_root/scenes/colonnade.glb" "$bench_root/paths/flythrough.json" -o "${out}_####.exr" \
           --frames "$frame" --integrator path --spp "$spp" --resolution "$resolution" --threads "$threads" \
           --seed "$seed" --overwrite "$@" 2>&1) || { echo "$result" | tail -5 >&2; exit 3; }
  sed -n 's/.*(\([0-9.]*\) s\/frame.*/\1/p' <<<"$result" | tail -1
}

echo "colonnade, flythrough frames $frames, ${resolution}, $spp spp, 4 bounces, $threads threads"
echo "load      $(uptime | sed 's/.*load average/load average/')"
echo "| frame | tree s/frame | power s/frame | tree relMSE | power relMSE | time ratio | error ratio at equal spp | efficiency ratio (error at equal time, power / tree) |"
echo "|---|---|---|---|---|---|---|---|"
for frame in $frames; do
  f=$(printf '%04d' "$frame")
  # Interleaved, so that a change in the machine's load hits both sides alike.
  t1=$(render "$work/tree_a" "$frame" 1 --light-tree)
  p1=$(render "$work/power_a" "$frame" 1)
  t2=$(render "$work/tree_b" "$frame" 2 --light-tree)
  p2=$(render "$work/power_b" "$frame" 2)
  read -r tree_err power_err < <(/usr/bin/python3 "$here/scene_tools.py" seedmse "$work/tree_a_$f.exr" "$work/tree_b_$f.exr" \
                                   "$work/power_a_$f.exr" "$work/power_b_$f.exr")
  awk -v f="$frame" -v t1="$t1" -v t2="$t2" -v p1="$p1" -v p2="$p2" -v te="$tree_err" -v pe="$power_err" 'BEGIN{
    t = (t1 + t2) / 2; p = (p1 + p2) / 2
    printf "| %s | %.2f | %.2f | %.5f | %.5f | %.2f | %.2fx | %.2fx |\n", f, t, p, te, pe, t / p, pe / te, (p * pe) / (t * te) }'
done
echo "load after: $(uptime | sed 's/.*load average/load average/')"
