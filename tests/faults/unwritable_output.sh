# An output folder that cannot be written: one error line naming it, exit code
# 2, before the scene is loaded (the scene here is not even valid glTF, so an
# error about it would mean the scene came first) and before any rendering.
# Root writes through permissions, so under root a read-only tmpfs (in a
# private mount namespace) stands in for the read-only folder.
if [[ -z ${CAMANIM_PRIVATE_MOUNTS:-} && $(id -u) -eq 0 ]] && command -v unshare > /dev/null &&
  unshare --mount --propagation private true 2> /dev/null; then
  CAMANIM_PRIVATE_MOUNTS=1 exec unshare --mount --propagation private bash "$0" "$@"
fi
source "$(dirname "${BASH_SOURCE[0]}")/../farm/common.sh"
echo '{"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 7}' > "$work/broken.gltf"
path=paths/flythrough.json

# $1: output pattern, $2: the error line expected, $3: what is being tested.
expect_refused() {
  set +e
  "$camanim" render "$work/broken.gltf" "$path" --frames 0-2 --resolution 32x18 -o "$1" > "$work/out.log" 2>&1
  local code=$?
  set -e
  [[ $code -eq 2 ]] || fail "$3: exit $code, not 2: $(cat "$work/out.log")"
  [[ $(cat "$work/out.log") == "$2" ]] || fail "$3: expected the one line '$2', got: $(cat "$work/out.log")"
}

# A file where the folder should be.
echo "not a folder" > "$work/file"
expect_refused "$work/file/frames/frame_####.png" "camanim: error: $work/file: cannot create files here: not a directory" \
  "a file in the folder's place"
[[ $(cat "$work/file") == "not a folder" ]] || fail "the file in the folder's place was changed"

# A folder without write permission: read-only for everyone, root included.
mkdir -p "$work/locked"
if [[ -n ${CAMANIM_PRIVATE_MOUNTS:-} ]]; then
  mount -t tmpfs -o ro,size=64k tmpfs "$work/locked" || fail "cannot mount a read-only tmpfs"
  trap 'umount "$work/locked" 2> /dev/null || true' EXIT
  reason="Read-only file system"
elif [[ $(id -u) -ne 0 ]]; then
  chmod a-w "$work/locked"
  trap 'chmod u+w "$work/locked"' EXIT
  reason="Permission denied"
else
  echo "skip: root without a private mount namespace cannot make a folder it cannot write (the file case passed)"
  exit 77
fi
expect_refused "$work/locked/frame_####.png" "camanim: error: $work/locked: cannot create files in the folder: $reason" \
  "a read-only folder"
expect_refused "$work/locked/deeper/frame_####.png" "camanim: error: $work/locked: cannot create files in the folder: $reason" \
  "a missing folder below a read-only one"
[[ -z $(ls -A "$work/locked") ]] || fail "files appeared in the read-only folder"
echo "ok: unwritable output folders refused with one line and exit 2 before the scene was read"
