# A real one-node Slurm cluster (slurm_cluster.sh): `farm slurm --submit
# --chunk 4` renders 24 frames of the default shot as a job array, the final
# job runs `status`, every frame equals a local render byte for byte, and the
# daemons the test started are stopped by pid.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/slurm_cluster.sh"
slurm_cluster_require
trap 'slurm_cluster_stop' EXIT
slurm_cluster_start "$work/cluster"
daemons=$(cat "$work"/cluster/*.pid)

shot=(scenes/colonnade.glb paths/flythrough.json --frames 0-23 --resolution 160x90 --integrator preview --spp 4)
out="$work/shot/frame_####.png"
"$camanim" farm slurm "${shot[@]}" -o "$out" --chunk 4 --submit > "$work/submit.txt" || fail "farm slurm failed"
cat "$work/submit.txt"
render_job=$(sed -n 's/^render job \([0-9]*\) (6 array tasks)$/\1/p' "$work/submit.txt")
status_job=$(sed -n "s/^status job \([0-9]*\) (after $render_job)\$/\1/p" "$work/submit.txt")
[[ -n $render_job && -n $status_job ]] || fail "no job ids in: $(cat "$work/submit.txt")"
grep -q '^#SBATCH --array=0-5$' "$work/shot/farm/render.sbatch" || fail "not a 6-task array: $(head -20 "$work/shot/farm/render.sbatch")"

slurm_wait_job "$render_job" 600
slurm_wait_job "$status_job" 120
grep -q '^complete$' "$work/shot/farm/logs/status_$status_job.log" ||
  fail "the final job did not find the shot complete: $(cat "$work/shot/farm/logs/status_$status_job.log")"
"$camanim" status "${shot[@]}" -o "$out" || fail "status does not report the shot complete"
for frame in $(seq 0 23); do
  [[ $(renders_of "$frame" "$work"/shot/farm/logs/render_"$render_job"_*.log) -eq 1 ]] || fail "frame $frame not rendered once"
done
no_claims_left "$work/shot"

"$camanim" render "${shot[@]}" -o "$work/local/frame_####.png" 2> "$work/local.log"
same_frames "$work/shot" "$work/local" 24

slurm_cluster_stop || fail "the test cluster did not stop"
trap - EXIT
for pid in $daemons; do
  ! kill -0 "$pid" 2>/dev/null || fail "daemon $pid still runs"
done
echo "ok: 24 frames over 6 array tasks, complete and identical to a local render; daemons stopped"
