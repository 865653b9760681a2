#!/usr/bin/env bash
# Installs the Debian 12 packages camanim needs, only those that are missing.
# Usage: scripts/install-deps.sh [--with-test-data] [--with-fuzz]
set -euo pipefail

packages=(g++ cmake ninja-build pkg-config
          libembree-dev libopenimageio-dev openimageio-tools libglm-dev libtinygltf-dev
          libtbb-dev nlohmann-json3-dev libcli11-dev catch2 fonts-dejavu-core)
for option in "$@"; do
  case "$option" in
    --with-test-data) packages+=(assimp-testmodels python3 python3-jsonschema) ;;
    --with-fuzz) packages+=(clang libclang-rt-14-dev) ;;  # scripts/sanitize.sh, scripts/fuzz.sh
  esac
done

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "camanim: installing ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  sudo_cmd=(sudo)
fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
