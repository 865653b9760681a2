#!/usr/bin/python3
# Helpers for bench/cycles_scenes.sh, run with Debian's Python:
#
#   scene_tools.py camera MODEL.glb      -> "px py pz tx ty tz" framing the model's bounds
#   scene_tools.py relmse IMAGE REFERENCE -> relative MSE of IMAGE against REFERENCE
#   scene_tools.py path PX PY PZ TX TY TZ VFOV W H OUT.json -> a still camanim camera path
#   scene_tools.py seedmse A1 A2 B1 B2   -> relative MSE of A and of B, from two seeds each
#
# Relative MSE is mean((x - r)^2 / (r^2 + 0.01)) over the pixels' RGB channels, the
# figure Rousselle et al. and the denoising literature use; 0.01 keeps black pixels finite.
import json
import math
import struct
import sys


def glb_json(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] == b"glTF":
        length = struct.unpack("<I", data[12:16])[0]
        return json.loads(data[20:20 + length])
    return json.loads(data)


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def node_matrix(node):
    if "matrix" in node:
        m = node["matrix"]  # column-major
        return [[m[c * 4 + r] for c in range(4)] for r in range(4)]
    tx, ty, tz = node.get("translation", [0, 0, 0])
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    sx, sy, sz = node.get("scale", [1, 1, 1])
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    return [[r[0][0] * sx, r[0][1] * sy, r[0][2] * sz, tx],
            [r[1][0] * sx, r[1][1] * sy, r[1][2] * sz, ty],
            [r[2][0] * sx, r[2][1] * sy, r[2][2] * sz, tz],
            [0, 0, 0, 1]]


def world_bounds(gltf):
    lower, upper = [math.inf] * 3, [-math.inf] * 3
    nodes = gltf.get("nodes", [])
    scene = gltf.get("scenes", [{}])[gltf.get("scene", 0)]
    identity = [[1 if i == j else 0 for j in range(4)] for i in range(4)]
    stack = [(n, identity) for n in scene.get("nodes", range(len(nodes)))]
    while stack:
        index, parent = stack.pop()
        node = nodes[index]
        world = mat_mul(parent, node_matrix(node))
        if "mesh" in node:
            for primitive in gltf["meshes"][node["mesh"]]["primitives"]:
                accessor = gltf["accessors"][primitive["attributes"]["POSITION"]]
                lo, hi = accessor["min"], accessor["max"]
                for corner in range(8):
                    p = [hi[k] if corner >> k & 1 else lo[k] for k in range(3)]
                    q = [sum(world[r][c] * p[c] for c in range(3)) + world[r][3] for r in range(3)]
                    lower = [min(a, b) for a, b in zip(lower, q)]
                    upper = [max(a, b) for a, b in zip(upper, q)]
        stack.extend((child, world) for child in node.get("children", []))
    return lower, upper


def camera(model, vfov=30.0):
    lower, upper = world_bounds(glb_json(model))
    centre = [(a + b) / 2 for a, b in zip(lower, upper)]
    radius = math.dist(lower, upper) / 2
    distance = 1.1 * radius / math.sin(math.radians(vfov) / 2)
    view = [0.62, 0.45, 0.64]  # a 3/4 view from above, +Y up
    norm = math.sqrt(sum(v * v for v in view))
    position = [c + distance * v / norm for c, v in zip(centre, view)]
    return position + centre


def relmse(image_path, reference_path):
    import numpy
    import OpenImageIO as oiio
    image = oiio.ImageBuf(image_path).get_pixels(oiio.FLOAT)[..., :3].astype(numpy.float64)
    reference = oiio.ImageBuf(reference_path).get_pixels(oiio.FLOAT)[..., :3].astype(numpy.float64)
    if image.shape != reference.shape:
        raise SystemExit(f"relmse: {image_path} is {image.shape}, {reference_path} is {reference.shape}")
    return float(numpy.mean((image - reference) ** 2 / (reference ** 2 + 0.01)))


def read_rgb(path):
    import numpy
    import OpenImageIO as oiio
    return oiio.ImageBuf(path).get_pixels(oiio.FLOAT)[..., :3].astype(numpy.float64)


def seed_mse(a1, a2, b1, b2):
    """Relative MSE of two unbiased estimators without a reference: for independent
    renders x, y of one estimator E[(x - y)^2] = 2 Var, so half their squared difference
    is its MSE. The four renders' mean stands in for the reference in the denominator."""
    import numpy
    images = [read_rgb(p) for p in (a1, a2, b1, b2)]
    mean = sum(images) / 4.0
    denominator = mean ** 2 + 0.01
    return [float(numpy.mean((x - y) ** 2 / denominator) / 2.0) for x, y in (images[:2], images[2:])]


def main():
    command, args = sys.argv[1], sys.argv[2:]
    if command == "camera":
        print(" ".join(f"{v:.6g}" for v in camera(args[0])))
    elif command == "relmse":
        print(f"{relmse(args[0], args[1]):.6g}")
    elif command == "seedmse":
        print(" ".join(f"{v:.6g}" for v in seed_mse(*args[:4])))
    elif command == "path":
        px, py, pz, tx, ty, tz, vfov = (float(a) for a in args[:7])
        width, height, out = int(args[7]), int(args[8]), args[9]
        key = {"position": [px, py, pz], "look_at": [tx, ty, tz]}
        path = {"fps": 1, "resolution": [width, height], "ends": "clamp", "timing": "keys", "vfov": vfov,
                "keyframes": [dict(key, time=0), dict(key, time=1)]}
        with open(out, "w") as f:
            json.dump(path, f)
    else:
        raise SystemExit(f"scene_tools.py: unknown command {command}")


main()
