# Robust under failure, on a real one-node Slurm cluster: one array task is
# cancelled in the middle of its chunk; `status` then lists what is left,
# re-running `farm slurm --submit` schedules only that, renders only that
# (counted from the logs), and the shot ends complete and identical to a
# local render byte for byte.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/slurm_cluster.sh"
slurm_cluster_require
trap 'slurm_cluster_stop' EXIT
slurm_cluster_start "$work/cluster"

# Frames slow enough (path tracing) for the cancel to land inside a chunk.
shot=(scenes/colonnade.glb paths/flythrough.json --frames 0-23 --resolution 96x54 --integrator path --spp 16)
out="$work/shot/frame_####.png"
"$camanim" farm slurm "${shot[@]}" -o "$out" --chunk 4 --max-parallel 1 --submit > "$work/submit1.txt" || fail "farm slurm failed"
first=$(sed -n 's/^render job \([0-9]*\) .*/\1/p' "$work/submit1.txt")
first_status=$(sed -n 's/^status job \([0-9]*\) .*/\1/p' "$work/submit1.txt")

# Task 2 renders frames 8-11: cancel it once its first frame is written.
for _ in $(seq 1 1200); do
  [[ -e $work/shot/frame_0008.png ]] && break
  sleep 0.1
done
[[ -e $work/shot/frame_0008.png ]] || fail "task 2 never wrote frame 8"
scancel "${first}_2"
slurm_wait_job "$first" 900
slurm_wait_job "$first_status" 120

set +e
"$camanim" status "${shot[@]}" -o "$out" --json > "$work/status1.json"
code=$?
set -e
[[ $code -eq 1 ]] || fail "status exited $code after the cancel (frame 11 was expected to be missing)"
done_before=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["counts"]["done"])' "$work/status1.json")
left=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["not_done"])' "$work/status1.json")
echo "after the cancel: $done_before frames done, left: $left"
((done_before >= 9 && done_before < 24)) || fail "$done_before frames done after cancelling task 2"

"$camanim" farm slurm "${shot[@]}" -o "$out" --chunk 4 --submit > "$work/submit2.txt" || fail "the re-submission failed"
second=$(sed -n 's/^render job \([0-9]*\) .*/\1/p' "$work/submit2.txt")
second_status=$(sed -n 's/^status job \([0-9]*\) .*/\1/p' "$work/submit2.txt")
grep -q "for $((24 - done_before)) of 24 frames" "$work/submit2.txt" || fail "the re-submission did not schedule only what was left: $(cat "$work/submit2.txt")"
slurm_wait_job "$second" 900
slurm_wait_job "$second_status" 120

rendered=$(cat "$work"/shot/farm/logs/render_"$second"_*.log | grep -c '(frame ' || true)
[[ $rendered -eq $((24 - done_before)) ]] || fail "the re-submission rendered $rendered frames, expected $((24 - done_before))"
"$camanim" status "${shot[@]}" -o "$out" || fail "the shot is not complete after the re-submission"
no_claims_left "$work/shot"

"$camanim" render "${shot[@]}" -o "$work/local/frame_####.png" 2> "$work/local.log"
same_frames "$work/shot" "$work/local" 24
echo "ok: cancelled task 2, re-submitted $((24 - done_before)) frames, complete and identical to a local render"
