#!/usr/bin/env bash
# Installs the Debian 12 packages camanim needs, only those that are missing.
# Usage: scripts/install-deps.sh [--with-test-data] [--with-fuzz]
set -euo pipefail

packages=(g++ cmake ninja-build pkg-config
          libembree-dev libopenimageio-dev openimageio-tools libglm-dev libtinygltf-dev
          libtbb-dev nlohmann-json3-dev libcli11-dev catch2 fonts-dejavu-core ffmpeg)
for option in "$@"; do
  case "$option" in
    # slurm-wlm and munge: the farm tests bring up a private one-node cluster (docs/farm.md).
    --with-test-data)
      # python3-numpy: tests/interchange/blender_check.py runs in Blender's (the system's) Python.
      packages+=(assimp-testmodels python3 python3-jsonschema python3-numpy slurm-wlm munge blender)
      # npm for the Khronos glTF Validator (below); a node from elsewhere already brings its own npm.
      if ! command -v npm >/dev/null; then packages+=(npm); fi
      ;;
    --with-fuzz) packages+=(clang libclang-rt-14-dev) ;;  # scripts/sanitize.sh, scripts/fuzz.sh
  esac
done

# The Khronos glTF Validator for the export tests, from the npm registry, pinned in
# tools/validator/package.json; installed here, never while the tests run.
install_validator() {
  local root validator_dir
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  validator_dir="$root/tools/validator"
  if [[ ! -d "$validator_dir/node_modules/gltf-validator" ]]; then
    echo "camanim: installing gltf-validator (npm) into tools/validator" >&2
    npm install --prefix "$validator_dir" --no-audit --no-fund --silent >/dev/null
  fi
}

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if ((${#missing[@]} == 0)); then
  if [[ "${1:-}" == "--with-test-data" ]]; then install_validator; fi
  exit 0
fi

echo "camanim: installing ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  sudo_cmd=(sudo)
fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
if [[ "${1:-}" == "--with-test-data" ]]; then install_validator; fi
