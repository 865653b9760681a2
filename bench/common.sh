# Shared by the comparison scripts: the fixed model and camera, defaults, installs.
# Sourced, not run.

bench_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD:-$bench_root/build}"
work=/tmp/camanim-bench
model=/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
# A 3/4 view of the engine (glTF coordinates, +Y up, vertical fov in degrees);
# bench/engine_camera.json holds the same camera as a camanim path.
position=(700 500 700)
look_at=(0 -40 0)
vfov=30

need_package() {  # command package
  command -v "$1" >/dev/null 2>&1 && return 0
  local sudo=""; [[ $(id -u) -ne 0 ]] && sudo=sudo
  echo "installing $2 (for $1)" >&2
  $sudo apt-get install -y "$2" >/dev/null
}
