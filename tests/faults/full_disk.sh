# A disk that fills up during a sequence: a tmpfs with room for two frames and
# part of a third, mounted in a private mount namespace (root only; skipped
# otherwise). The render stops with one error line naming the frame and the
# cause, exit code 2; the frame that did not fit leaves no file, partial or
# hidden; the frames written before are untouched.
if [[ -z ${CAMANIM_PRIVATE_MOUNTS:-} ]]; then
  if [[ $(id -u) -ne 0 ]]; then
    echo "skip: mounting a small tmpfs needs root (this test runs as uid $(id -u))"
    exit 77
  fi
  if ! command -v unshare > /dev/null || ! unshare --mount --propagation private true 2> /dev/null; then
    echo "skip: cannot make a private mount namespace here (unshare --mount failed)"
    exit 77
  fi
  CAMANIM_PRIVATE_MOUNTS=1 exec unshare --mount --propagation private bash "$0" "$@"
fi
source "$(dirname "${BASH_SOURCE[0]}")/../farm/common.sh"
# Frames of about 7.8 KB: two pages each, so the third frame finds one page and is cut short.
shot=(scenes/colonnade.glb paths/flythrough.json --resolution 160x90 --integrator eyelight --threads 2)

"$camanim" render "${shot[@]}" --frames 0-5 -o "$work/whole/frame_####.png" > "$work/whole.log" 2>&1 ||
  fail "the reference render failed: $(cat "$work/whole.log")"
page=$(getconf PAGESIZE)
pages_of() { echo $((($(stat -c %s "$1") + page - 1) / page)); }
p0=$(pages_of "$work/whole/frame_0000.png")
p1=$(pages_of "$work/whole/frame_0001.png")
p2=$(pages_of "$work/whole/frame_0002.png")
((p2 >= 2)) || fail "frame 2 fits in one page; the test needs frames larger than $page bytes"
mkdir -p "$work/disk"
if ! mount -t tmpfs -o "size=$(((p0 + p1 + p2 - 1) * page))" tmpfs "$work/disk" 2> "$work/mount.log"; then
  echo "skip: cannot mount a tmpfs here: $(cat "$work/mount.log")"
  exit 77
fi
trap 'umount "$work/disk" 2> /dev/null || true' EXIT
out="$work/disk/frame_####.png"

"$camanim" render "${shot[@]}" --frames 0-1 -o "$out" > "$work/first.log" 2>&1 || fail "frames 0-1 did not fit: $(cat "$work/first.log")"
written=$(stat -c '%i %Y %s' "$work"/disk/frame_000[01].png)

set +e
"$camanim" render "${shot[@]}" --frames 0-5 -o "$out" --skip-existing > "$work/full.log" 2>&1
code=$?
set -e
[[ $code -eq 2 ]] || fail "a full disk exited $code, not 2: $(cat "$work/full.log")"
expected="camanim: error: $work/disk/frame_0002.png: cannot write the file: No space left on device"
[[ $(tail -n 1 "$work/full.log") == "$expected" ]] || fail "the last line is not the error expected ($expected): $(cat "$work/full.log")"
# Besides the error, only the run's own note and frame 2's progress line: the
# error follows the frame it is about, not a later frame's line.
others=$(head -n -1 "$work/full.log" | grep -v -E '^(camanim: keeping 2 of 6 frames|frame 1/4 \(frame 0002\))' || true)
[[ -z $others ]] || fail "more than one line of error: $others"
[[ ! -e $work/disk/frame_0002.png ]] || fail "frame 2 was written although it did not fit ($(stat -c %s "$work/disk/frame_0002.png") bytes)"
left=$(find "$work/disk" -name '.*' -type f)
[[ -z $left ]] || fail "a temporary was left behind: $left"
[[ $(stat -c '%i %Y %s' "$work"/disk/frame_000[01].png) == "$written" ]] || fail "frames 0 and 1 were touched"
cmp -s "$work/disk/frame_0000.png" "$work/whole/frame_0000.png" || fail "frame 0 differs"
cmp -s "$work/disk/frame_0001.png" "$work/whole/frame_0001.png" || fail "frame 1 differs"
[[ $(find "$work/disk" -type f | wc -l) -eq 2 ]] || fail "files other than frames 0 and 1: $(ls -A "$work/disk")"
echo "ok: the full disk stopped the run at frame 2 with one line and exit 2; frames 0 and 1 untouched, nothing partial"
