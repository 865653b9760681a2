# `camanim render` killed with SIGKILL in the middle of a frame, then run again
# with --skip-existing: the sequence is byte for byte the one an uninterrupted
# render gives, the frames finished before the kill are kept, and no temporary
# is left, not even the one a kill during a frame's write leaves.
source "$(dirname "${BASH_SOURCE[0]}")/../farm/common.sh"
# About 0.3 s a frame on one thread (more under the sanitizers): the kill lands inside a frame.
shot=(scenes/colonnade.glb paths/flythrough.json --frames 0-3 --resolution 64x36 --integrator eyelight --spp 384 --threads 1)

"$camanim" render "${shot[@]}" -o "$work/whole/frame_####.png" > "$work/whole.log" 2>&1 ||
  fail "the uninterrupted render failed: $(cat "$work/whole.log")"

"$camanim" render "${shot[@]}" -o "$work/resumed/frame_####.png" > "$work/killed.log" 2>&1 &
victim=$!
wait_for_file "$work/resumed/frame_0000.png" "$work/killed.log"
kill -9 "$victim"
wait "$victim" 2>/dev/null && fail "the render ended by itself before the kill"
kept=$(find "$work/resumed" -name 'frame_*.png' | wc -l)
((kept >= 1 && kept < 4)) || fail "$kept frames after the kill: it did not land inside the sequence; make frames slower"
for file in "$work"/resumed/frame_*.png; do
  cmp -s "$file" "$work/whole/$(basename "$file")" || fail "$file, written before the kill, is not complete"
done
before_kill=$(stat -c '%i %Y' "$work/resumed/frame_0000.png")

# A kill during a write leaves the writer's hidden temporary (this host, its pid);
# the real one is left only when the kill lands in the write, so the test plants it.
host=$(hostname)
host=${host%%.*}
head -c 1000 "$work/whole/frame_0000.png" > "$work/resumed/.frame_000$kept.tmp-$host-$victim-$kept.png"

"$camanim" render "${shot[@]}" -o "$work/resumed/frame_####.png" --skip-existing > "$work/resumed.log" 2>&1 ||
  fail "the resumed render failed: $(cat "$work/resumed.log")"
grep -q "keeping $kept of 4 frames that are up to date" "$work/resumed.log" || fail "frames were not kept: $(cat "$work/resumed.log")"
grep -qF "removed $work/resumed/.frame_000$kept.tmp-$host-$victim-$kept.png, a temporary whose writer is gone" "$work/resumed.log" ||
  fail "the stale temporary was not reported removed: $(cat "$work/resumed.log")"
[[ $(renders_of 0 "$work/resumed.log") -eq 0 ]] || fail "frame 0, finished before the kill, was rendered again"
[[ $(stat -c '%i %Y' "$work/resumed/frame_0000.png") == "$before_kill" ]] || fail "frame 0 was rewritten"
same_frames "$work/resumed" "$work/whole" 4
no_claims_left "$work/resumed"
echo "ok: killed after $kept frames; resumed into a byte-identical sequence with no temporary left"
