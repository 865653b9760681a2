#!/usr/bin/env bash
# The sanitizer build (docs/reliability.md): Debian's clang with AddressSanitizer
# and UndefinedBehaviorSanitizer, plus the libFuzzer targets, into
# build-sanitize/ (or $CAMANIM_SANITIZE_DIR); runs the whole test suite under it.
# Any sanitizer report fails the test that triggered it. -O1 with line tables
# only: quick to build, and reports still name files and lines.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh" --with-test-data --with-fuzz

build_dir="${CAMANIM_SANITIZE_DIR:-$root/build-sanitize}"
CAMANIM_BUILD_DIR="$build_dir" "$root/scripts/build.sh" -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" \
  -DCAMANIM_SANITIZE=address,undefined -DCAMANIM_FUZZ=ON "$@"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/scripts/lsan.supp:print_suppressions=0}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# The Slurm tests start a cluster and drive the claim code that farm.concurrent_workers
# already runs here; leaving them out keeps .ci/run inside its 45 minutes (docs/reliability.md).
(cd "$build_dir" && ctest --output-on-failure --parallel "$(nproc)" -E '^farm\.slurm')
