# Three workers started together over one frame list on one folder: every
# frame is rendered exactly once (counted from their logs), no claim is left,
# `status` says complete, and the frames equal a one-process render byte for byte.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
shot=(scenes/colonnade.glb paths/flythrough.json --frames 0-23 --resolution 160x90 --integrator preview --spp 4 --threads 1)

pids=()
for worker in 1 2 3; do
  "$camanim" render "${shot[@]}" -o "$work/shared/frame_####.png" --claim > "$work/worker$worker.log" 2>&1 &
  pids+=($!)
done
for pid in "${pids[@]}"; do
  wait "$pid" || fail "a worker failed: $(cat "$work"/worker*.log)"
done

for frame in $(seq 0 23); do
  renders=$(renders_of "$frame" "$work"/worker*.log)
  [[ $renders -eq 1 ]] || fail "frame $frame rendered $renders times"
done
for worker in 1 2 3; do
  echo "worker $worker rendered $(grep -c '(frame ' "$work/worker$worker.log" || true) frames," \
       "left $(grep -c 'claimed by' "$work/worker$worker.log" || true) to the others"
done
no_claims_left "$work/shared"
"$camanim" status "${shot[@]}" -o "$work/shared/frame_####.png" || fail "status does not report the shot complete"

"$camanim" render "${shot[@]}" -o "$work/local/frame_####.png" 2> "$work/local.log"
same_frames "$work/shared" "$work/local" 24
echo "ok: 24 frames rendered once each by 3 workers, identical to one process"
