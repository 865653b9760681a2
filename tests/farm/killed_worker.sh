# A worker killed with SIGKILL in the middle of a frame leaves no frame file,
# only its claim; `status` reports the claim abandoned (its process is gone),
# and the next worker takes it over and completes the shot. A worker stopped
# with SIGTERM (scancel, shutdown) removes its claim as it ends.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
shot=(scenes/colonnade.glb paths/flythrough.json --frames 0-1 --resolution 96x54 --integrator path --spp 32 --threads 1)
out="$work/shot/frame_####.png"

"$camanim" render "${shot[@]}" -o "$out" --claim > "$work/killed.log" 2>&1 &
victim=$!
wait_for_file "$work/shot/frame_0000.png.claim" "$work/killed.log"
kill -9 "$victim"
wait "$victim" 2>/dev/null || true
[[ ! -e $work/shot/frame_0000.png ]] || fail "frame 0 was finished before the kill; make it slower"
[[ -z $(find "$work/shot" -name 'frame_*.png') ]] || fail "a frame file exists after the kill"

set +e
"$camanim" status "${shot[@]}" -o "$out" > "$work/status_killed.txt"
code=$?
set -e
[[ $code -eq 1 ]] || fail "status exited $code on an incomplete shot"
grep -q "frame 0000: abandoned by .*process $victim is gone" "$work/status_killed.txt" ||
  fail "status does not report the abandoned claim: $(cat "$work/status_killed.txt")"
grep -q "not done: --frames 0-1" "$work/status_killed.txt" || fail "status does not list the frames left"

"$camanim" render "${shot[@]}" -o "$out" --claim > "$work/taker.log" 2>&1 || fail "the second worker failed: $(cat "$work/taker.log")"
grep -q "frame 0000: taking over from .*:$victim .*process $victim is gone" "$work/taker.log" ||
  fail "no takeover in the log: $(cat "$work/taker.log")"
[[ $(renders_of 0 "$work/taker.log") -eq 1 ]] || fail "frame 0 was not rendered by the second worker"
no_claims_left "$work/shot"
"$camanim" status "${shot[@]}" -o "$out" > /dev/null || fail "the shot is not complete after the takeover"

"$camanim" render "${shot[@]}" -o "$work/terminated/frame_####.png" --claim > "$work/terminated.log" 2>&1 &
stopped=$!
wait_for_file "$work/terminated/frame_0000.png.claim" "$work/terminated.log"
kill -TERM "$stopped"
wait "$stopped" 2>/dev/null || true
[[ ! -e $work/terminated/frame_0000.png ]] || fail "frame 0 was finished before SIGTERM; make it slower"
no_claims_left "$work/terminated"
echo "ok: the killed worker's claim was taken over and the shot completed; SIGTERM left no claim"
