# Shared by the farm tests: arguments, failure, and checks on a shot's files.
# Usage of every test: TEST.sh CAMANIM SOURCE_DIR WORK_DIR
set -euo pipefail
camanim=$1
source_dir=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$source_dir"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# How many progress lines ("frame i/N (frame 0007) ...") name frame $1 in the logs $2...
renders_of() {
  local label
  label=$(printf '(frame %04d)' "$1")
  shift
  cat "$@" | grep -cF "$label" || true
}

# Waits (at most 30 s) for file $1 to appear; fails naming $2 (a log) when it does not.
wait_for_file() {
  for _ in $(seq 1 600); do
    [[ -e $1 ]] && return 0
    sleep 0.05
  done
  fail "$1 never appeared: $(cat "$2")"
}

# Fails when folder $1 holds a claim file or a temporary.
no_claims_left() {
  local left
  left=$(find "$1" -maxdepth 1 \( -name '*.claim' -o -name '*.claim.*' -o -name '.*tmp-*' \) | head -5)
  [[ -z $left ]] || fail "left behind in $1: $left"
}

# Fails unless every frame_NNNN.png of folder $1 equals, byte for byte, the one in $2 (and there are $3).
same_frames() {
  local count=0 file
  for file in "$2"/frame_*.png; do
    cmp -s "$file" "$1/$(basename "$file")" || fail "$1/$(basename "$file") differs from $file"
    count=$((count + 1))
  done
  [[ $count -eq $3 ]] || fail "$count frames in $2, expected $3"
}
