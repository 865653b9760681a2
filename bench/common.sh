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

# Reads "--some-name VALUE" options into the variables the script names (here
# some_name), so each script lists its options once. -h/--help prints the
# script's usage comment (lines USAGE, e.g. '2,16p'); "--" ends the options and
# leaves the rest in the array passthrough.
passthrough=()
parse_options() {  # "name1 name2 ..." USAGE "$@"
  local allowed=" $1 " usage="$2" name
  shift 2
  while [[ $# -gt 0 ]]; do
    case "$1" in
      -h|--help) sed -n "$usage" "$0"; exit 0 ;;
      --) shift; passthrough=("$@"); return 0 ;;
      --?*)
        name="${1#--}"
        name="${name//-/_}"
        if [[ "$allowed" == *" $name "* && $# -ge 2 ]]; then
          printf -v "$name" '%s' "$2"
          shift 2
          continue
        fi ;;
    esac
    echo "$(basename "$0"): unknown option $1 (or its value is missing)" >&2
    exit 2
  done
}
