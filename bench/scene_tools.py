#!/usr/bin/python3
# Helpers for bench/cycles_scenes.sh, run with Debian's Python:
#
#   scene_tools.py camera MODEL.glb      -> "px py pz tx ty tz" framing the model's bounds
#   scene_tools.py relmse IMAGE REFERENCE -> relative MSE of IMAGE against REFERENCE
#   scene_tools.py path PX PY PZ TX TY TZ VFOV W H OUT.json -> a still camanim camera path
#   scene_tools.py seedmse A1 A2 B1 B2   -> relative MSE of A and of B, from two seeds each
#   scene_tools.py manylights OUT.gltf N -> a 40 m hall floor under N small emissive panels and pillars
#   scene_tools.py keeplights IN.glb OUT.glb sun,points,lanterns,braziers,strips
#                                        -> the colonnade with only the named lights on (the sky stays)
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


def many_lights(out, count):
    """A 40 m hall floor lit only by `count` equal 0.3 m ceiling panels (a jittered
    grid at 2.6-3.2 m; each lights mainly the floor below it) with 81 pillars that
    cast shadows: the case a light tree is for, where choosing by power is choosing
    uniformly. Deterministic (fixed seed)."""
    import base64
    import random
    rng = random.Random(7)
    positions, indices = [], []

    def quad(corners):
        base = len(positions)
        positions.extend(corners)
        indices.extend([base, base + 1, base + 2, base, base + 2, base + 3])

    def box(lo, hi):
        (x0, y0, z0), (x1, y1, z1) = lo, hi
        for c in ([(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)], [(x1, y0, z0), (x0, y0, z0), (x0, y1, z0), (x1, y1, z0)],
                  [(x1, y0, z1), (x1, y0, z0), (x1, y1, z0), (x1, y1, z1)], [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)],
                  [(x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (x0, y1, z0)]):
            quad(c)

    half = 20.0
    quad([(-half, 0, half), (half, 0, half), (half, 0, -half), (-half, 0, -half)])  # floor, facing +Y
    for i in range(-4, 5):
        for j in range(-4, 5):
            x, z = 4.0 * i + 2.0, 4.0 * j + 2.0
            box((x - 0.25, 0, z - 0.25), (x + 0.25, 3.0, z + 0.25))
    grey = (positions, indices)
    positions, indices = [], []
    side = max(1, round(math.sqrt(count)))
    lights = 0
    for i in range(side):
        for j in range(side):
            if lights == count:
                break
            x = -half + (i + 0.5 + rng.uniform(-0.3, 0.3)) * 2 * half / side
            z = -half + (j + 0.5 + rng.uniform(-0.3, 0.3)) * 2 * half / side
            y, r = 2.6 + rng.uniform(0, 0.6), 0.15
            quad([(x - r, y, z - r), (x + r, y, z - r), (x + r, y, z + r), (x - r, y, z + r)])  # facing -Y
            lights += 1
    panels = (positions, indices)
    blob, views, accessors, meshes = b"", [], [], []
    for name, (pos, idx) in (("floor_and_pillars", grey), ("panels", panels)):
        p = struct.pack(f"<{3 * len(pos)}f", *[c for v in pos for c in v])
        k = struct.pack(f"<{len(idx)}I", *idx)
        for data, target in ((p, 34962), (k, 34963)):
            views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
            blob += data
        lo = [min(v[a] for v in pos) for a in range(3)]
        hi = [max(v[a] for v in pos) for a in range(3)]
        accessors.append({"bufferView": len(views) - 2, "componentType": 5126, "count": len(pos), "type": "VEC3", "min": lo, "max": hi})
        accessors.append({"bufferView": len(views) - 1, "componentType": 5125, "count": len(idx), "type": "SCALAR"})
        meshes.append({"name": name, "primitives": [{"attributes": {"POSITION": len(accessors) - 2}, "indices": len(accessors) - 1,
                                                     "material": len(meshes)}]})
    materials = [{"name": "grey", "pbrMetallicRoughness": {"baseColorFactor": [0.6, 0.6, 0.6, 1], "metallicFactor": 0, "roughnessFactor": 0.8}},
                 {"name": "panel", "emissiveFactor": [1.0, 0.8, 0.6], "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 30.0}},
                  "pbrMetallicRoughness": {"baseColorFactor": [0.1, 0.1, 0.1, 1]}}]
    gltf = {"asset": {"version": "2.0", "generator": "camanim bench/scene_tools.py manylights"},
            "extensionsUsed": ["KHR_materials_emissive_strength"], "scene": 0, "scenes": [{"nodes": [0, 1]}],
            "nodes": [{"name": "floor_and_pillars", "mesh": 0}, {"name": "panels", "mesh": 1}], "meshes": meshes,
            "materials": materials, "accessors": accessors, "bufferViews": views,
            "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}]}
    with open(out, "w") as f:
        json.dump(gltf, f)
    return lights


def keep_lights(source, target, keep):
    """Copies a GLB, zeroing the punctual lights and the colonnade's emissive
    materials not named in `keep` (directional lights are "sun", point and spot
    lights "points"), to measure what each kind of light contributes."""
    with open(source, "rb") as f:
        data = f.read()
    length = struct.unpack("<I", data[12:16])[0]
    gltf, rest = json.loads(data[20:20 + length]), data[20 + length:]
    for light in gltf.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", []):
        if ("sun" if light["type"] == "directional" else "points") not in keep:
            light["intensity"] = 0.0
    groups = {"lantern_glow": "lanterns", "brazier_flame": "braziers", "glow_strip": "strips"}
    for material in gltf.get("materials", []):
        if material.get("name") in groups and groups[material["name"]] not in keep:
            material["emissiveFactor"] = [0.0, 0.0, 0.0]
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    header = struct.pack("<III", 0x46546C67, 2, 20 + len(text) + len(rest)) + struct.pack("<II", len(text), 0x4E4F534A)
    with open(target, "wb") as f:
        f.write(header + text + rest)


def main():
    command, args = sys.argv[1], sys.argv[2:]
    if command == "camera":
        print(" ".join(f"{v:.6g}" for v in camera(args[0])))
    elif command == "relmse":
        print(f"{relmse(args[0], args[1]):.6g}")
    elif command == "seedmse":
        print(" ".join(f"{v:.6g}" for v in seed_mse(*args[:4])))
    elif command == "keeplights":
        keep_lights(args[0], args[1], set(args[2].split(",")))
    elif command == "manylights":
        print(many_lights(args[0], int(args[1])))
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
