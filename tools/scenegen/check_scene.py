#!/usr/bin/python3
"""Sanity checks for a generated GLB (scenes/colonnade.glb), independent of the
C++ generator and of camanim's loader.

  check_scene.py SCENE.glb                     structure, counts, bounds
  check_scene.py SCENE.glb --samples S.jsonl   also: every camera sample stays
                                               --clearance metres from geometry

S.jsonl is `camanim sample PATH` output (one JSON object per line with a
"position"). The clearance check needs numpy (Debian: /usr/bin/python3 with
python3-numpy). Exit code 0 when all checks pass, 1 otherwise.
"""
import argparse
import json
import math
import struct
import sys

COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}
FORMATS = {5123: "H", 5125: "I", 5126: "f"}


def read_glb(path):
    data = open(path, "rb").read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert magic == 0x46546C67 and version == 2, "not a glTF 2.0 GLB"
    assert length == len(data), f"header length {length} != file size {len(data)}"
    json_length, json_type = struct.unpack_from("<II", data, 12)
    assert json_type == 0x4E4F534A and json_length % 4 == 0
    document = json.loads(data[20:20 + json_length])
    bin_length, bin_type = struct.unpack_from("<II", data, 20 + json_length)
    assert bin_type == 0x004E4942 and bin_length % 4 == 0
    binary = data[28 + json_length:28 + json_length + bin_length]
    assert len(binary) == bin_length
    return document, binary


def accessor_values(document, binary, index):
    accessor = document["accessors"][index]
    view = document["bufferViews"][accessor["bufferView"]]
    width = COMPONENTS[accessor["type"]]
    fmt = FORMATS[accessor["componentType"]]
    start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
    count = accessor["count"] * width
    assert start + count * struct.calcsize(fmt) <= view.get("byteOffset", 0) + view["byteLength"]
    flat = struct.unpack_from(f"<{count}{fmt}", binary, start)
    return [flat[i:i + width] for i in range(0, count, width)] if width > 1 else list(flat)


def quat_rotate(q, v):
    x, y, z, w = q
    # v' = v + 2w (u x v) + 2 u x (u x v), u = (x, y, z)
    ux = (y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0])
    uux = (y * ux[2] - z * ux[1], z * ux[0] - x * ux[2], x * ux[1] - y * ux[0])
    return tuple(v[i] + 2 * w * ux[i] + 2 * uux[i] for i in range(3))


def check_structure(document, binary):
    problems = []
    for i, view in enumerate(document["bufferViews"]):
        if view.get("byteOffset", 0) + view["byteLength"] > len(binary):
            problems.append(f"bufferViews[{i}] runs past the BIN chunk")
    mesh_triangles = []
    for m, mesh in enumerate(document["meshes"]):
        triangles = 0
        for p, primitive in enumerate(mesh["primitives"]):
            attributes = primitive["attributes"]
            positions = accessor_values(document, binary, attributes["POSITION"])
            accessor = document["accessors"][attributes["POSITION"]]
            for axis in range(3):
                lo = min(v[axis] for v in positions)
                hi = max(v[axis] for v in positions)
                if not (math.isclose(lo, accessor["min"][axis], abs_tol=1e-6)
                        and math.isclose(hi, accessor["max"][axis], abs_tol=1e-6)):
                    problems.append(f"meshes[{m}] primitive {p}: POSITION min/max wrong")
            for name in ("NORMAL", "TEXCOORD_0", "TANGENT"):
                if name in attributes and document["accessors"][attributes[name]]["count"] != len(positions):
                    problems.append(f"meshes[{m}] primitive {p}: {name} count differs from POSITION")
            normals = accessor_values(document, binary, attributes["NORMAL"])
            if any(abs(math.sqrt(sum(c * c for c in n)) - 1) > 1e-3 for n in normals):
                problems.append(f"meshes[{m}] primitive {p}: normals not unit length")
            indices = accessor_values(document, binary, primitive["indices"])
            if len(indices) % 3 or max(indices) >= len(positions):
                problems.append(f"meshes[{m}] primitive {p}: bad indices")
            if not 0 <= primitive["material"] < len(document["materials"]):
                problems.append(f"meshes[{m}] primitive {p}: bad material")
            triangles += len(indices) // 3
        mesh_triangles.append(triangles)
    for t, texture in enumerate(document.get("textures", [])):
        image = document["images"][texture["source"]]
        view = document["bufferViews"][image["bufferView"]]
        start = view.get("byteOffset", 0)
        if binary[start:start + 8] != b"\x89PNG\r\n\x1a\n":
            problems.append(f"textures[{t}]: image is not a PNG")
    return mesh_triangles, problems


def world_triangles(document, binary):
    """All instanced triangles in world space (the scene is flat: root nodes only)."""
    import numpy as np
    result = []
    for node in document["nodes"]:
        if "mesh" not in node:
            continue
        q = node.get("rotation", [0, 0, 0, 1])
        t = node.get("translation", [0, 0, 0])
        x, y, z, w = q
        rotation = np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        for primitive in document["meshes"][node["mesh"]]["primitives"]:
            positions = np.array(accessor_values(document, binary, primitive["attributes"]["POSITION"]))
            indices = np.array(accessor_values(document, binary, primitive["indices"])).reshape(-1, 3)
            world = positions @ rotation.T + np.array(t)
            result.append(world[indices])
    return np.concatenate(result)


def point_triangle_distances(point, triangles):
    """Exact distance from one point to each triangle (n x 3 x 3)."""
    import numpy as np
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    normal = np.cross(b - a, c - a)
    length = np.linalg.norm(normal, axis=1)
    normal = normal / np.maximum(length, 1e-30)[:, None]
    plane_distance = np.einsum("ij,ij->i", point - a, normal)
    projected = point - plane_distance[:, None] * normal
    inside = np.ones(len(triangles), dtype=bool)
    for p, q in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("ij,ij->i", np.cross(q - p, projected - p), normal) >= 0
    best = np.where(inside, np.abs(plane_distance), np.inf)
    for p, q in ((a, b), (b, c), (c, a)):
        edge = q - p
        u = np.clip(np.einsum("ij,ij->i", point - p, edge) / np.maximum(np.einsum("ij,ij->i", edge, edge), 1e-30), 0, 1)
        best = np.minimum(best, np.linalg.norm(point - (p + u[:, None] * edge), axis=1))
    return best


def check_clearance(document, binary, samples_path, clearance):
    import numpy as np
    triangles = world_triangles(document, binary)
    lo, hi = triangles.min(axis=1), triangles.max(axis=1)
    worst = (math.inf, None, None)
    problems = []
    for line in open(samples_path):
        if not line.strip():
            continue
        sample = json.loads(line)
        point = np.array(sample["position"])
        # Only triangles whose bounding box is near the point can be near it.
        gap = np.maximum(np.maximum(lo - point, point - hi), 0)
        near = np.linalg.norm(gap, axis=1) < clearance + 5.0
        if not near.any():
            continue
        distances = point_triangle_distances(point, triangles[near])
        nearest = float(distances.min())
        if nearest < worst[0]:
            worst = (nearest, sample.get("frame"), sample["position"])
        if nearest < clearance:
            problems.append(f"frame {sample.get('frame')} at {sample['position']}: {nearest:.3f} m from geometry")
    return worst, problems


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scene")
    parser.add_argument("--samples", help="camanim sample output (JSONL) to check for clearance")
    parser.add_argument("--clearance", type=float, default=0.5, help="metres (default 0.5)")
    parser.add_argument("--min-triangles", type=int, default=100_000,
                        help="required instanced triangle count (default 100000)")
    args = parser.parse_args()

    document, binary = read_glb(args.scene)
    mesh_triangles, problems = check_structure(document, binary)
    instanced = sum(mesh_triangles[n["mesh"]] for n in document["nodes"] if "mesh" in n)
    instances = {}
    for node in document["nodes"]:
        if "mesh" in node:
            instances[node["mesh"]] = instances.get(node["mesh"], 0) + 1
    lights = document["extensions"]["KHR_lights_punctual"]["lights"]
    print(f"{args.scene}: {sum(mesh_triangles)} unique triangles, {instanced} instanced")
    for m, mesh in enumerate(document["meshes"]):
        print(f"  mesh {mesh['name']:<16} {mesh_triangles[m]:>7} triangles x {instances.get(m, 0)}")
    print(f"  {len(document['materials'])} materials, {len(document.get('textures', []))} textures, "
          f"{len(lights)} lights ({', '.join(sorted({l['type'] for l in lights}))}), "
          f"{len(document.get('cameras', []))} camera(s), {len(document['nodes'])} nodes")
    if instanced < args.min_triangles:
        problems.append(f"only {instanced} instanced triangles (< {args.min_triangles})")
    if not any(l["type"] == "directional" for l in lights):
        problems.append("no directional light")
    if not any("camera" in n for n in document["nodes"]):
        problems.append("no camera node")
    for node in document["nodes"]:
        if "rotation" in node and abs(math.sqrt(sum(c * c for c in node["rotation"])) - 1) > 1e-5:
            problems.append(f"node {node['name']}: rotation is not a unit quaternion")
    if args.samples:
        (nearest, frame, position), clearance_problems = check_clearance(document, binary, args.samples, args.clearance)
        print(f"  path: nearest approach {nearest:.3f} m (frame {frame} at {position})")
        problems += clearance_problems
    for problem in problems:
        print("FAIL:", problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
