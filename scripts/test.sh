#!/usr/bin/env bash
# The README's test command: installs what is missing, builds (Release) and runs
# every test with CTest, then proves the animation layer builds and passes
# without Embree, OpenImageIO or tinygltf (CAMANIM_RENDERING=OFF).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh" --with-test-data

build_dir="${CAMANIM_BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
(cd "$build_dir" && ctest --output-on-failure --parallel "$(nproc)")

lite_dir="$build_dir-lite"
CAMANIM_BUILD_DIR="$lite_dir" "$root/scripts/build.sh" -DCAMANIM_RENDERING=OFF
(cd "$lite_dir" && ctest --output-on-failure --parallel "$(nproc)")
