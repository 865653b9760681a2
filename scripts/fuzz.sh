#!/usr/bin/env bash
# Runs each libFuzzer target of the sanitizer build (scripts/sanitize.sh builds
# it) for SECONDS (default 60), two at a time, seeded from the project's own
# files and the shared glTF corpus. New inputs collect in
# build-sanitize/fuzz-corpus/<target>; a crash leaves its input in
# build-sanitize/fuzz-crashes/ and fails the run (docs/reliability.md).
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${CAMANIM_SANITIZE_DIR:-$root/build-sanitize}"
seconds="${1:-60}"
shift || true
targets=("$@")
((${#targets[@]})) || targets=(fuzz_path fuzz_frame_list fuzz_gltf fuzz_manifest)
corpus_dir="${CAMANIM_CORPUS_DIR:-$root/../shared/corpus/gltf}"
[[ -d "$corpus_dir" ]] || corpus_dir=/work/shared/corpus/gltf

seeds_for() {
  case "$1" in
    fuzz_path) echo "$root/paths $root/tests/cli/data $root/tests/reference/paths" ;;
    fuzz_frame_list) echo "$root/fuzz/seeds/frame_list" ;;
    fuzz_gltf) echo "$root/tests/scene/data $root/tests/reference/scenes $( [[ -d "$corpus_dir" ]] && echo "$corpus_dir")" ;;
    fuzz_manifest)
      mkdir -p "$build_dir/fuzz-seeds/manifest"
      cp "$root/tests/reference/manifest.json" "$build_dir/fuzz-seeds/manifest/"
      echo "$build_dir/fuzz-seeds/manifest" ;;
  esac
}

export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/scripts/lsan.supp:print_suppressions=0}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
mkdir -p "$build_dir/fuzz-crashes"
run_one() {
  local target="$1" work="$build_dir/fuzz-corpus/$1"
  mkdir -p "$work"
  # shellcheck disable=SC2046
  "$build_dir/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$build_dir/fuzz-crashes/$target-" "$work" $(seeds_for "$target") \
    >"$build_dir/fuzz-$target.log" 2>&1 || { echo "fuzz: $target failed; see $build_dir/fuzz-$target.log" >&2; tail -40 "$build_dir/fuzz-$target.log" >&2; return 1; }
  echo "fuzz: $target: $(grep -E '^stat::number_of_executed_units' "$build_dir/fuzz-$target.log" | awk '{print $2}') inputs in ${seconds} s, no crash"
}

status=0
pids=()
for target in "${targets[@]}"; do
  run_one "$target" & pids+=($!)
  if ((${#pids[@]} == 2)); then
    wait "${pids[0]}" || status=1
    wait "${pids[1]}" || status=1
    pids=()
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
exit $status
