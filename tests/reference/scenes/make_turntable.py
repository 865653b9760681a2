#!/usr/bin/python3
"""Writes turntable.gltf beside this script: the animated scene of the regression
case `animated-blur` (a grey floor, a bar spinning about +Y at two turns a second,
a cube sliding along x at 12 m/s, a static post). Byte-identical on every run;
run it again only to change the scene on purpose (and regenerate the case's
references with `camanim regress tests/reference/manifest.json --case animated-blur --update`)."""
import base64
import json
import math
import os
import struct

data = bytearray()
gltf = {"asset": {"version": "2.0", "generator": "camanim tests/reference/scenes/make_turntable.py"},
        "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [], "materials": [],
        "accessors": [], "bufferViews": [], "animations": [{"name": "spin and slide", "samplers": [], "channels": []}]}


def accessor(values, kind, components, bounds=False):
    offset = len(data)
    data.extend(struct.pack("<%df" % len(values), *values))
    gltf["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": 4 * len(values)})
    entry = {"bufferView": len(gltf["bufferViews"]) - 1, "componentType": 5126,
             "count": len(values) // components, "type": kind}
    if bounds:
        entry["min"] = [min(values[c::components]) for c in range(components)]
        entry["max"] = [max(values[c::components]) for c in range(components)]
    gltf["accessors"].append(entry)
    return len(gltf["accessors"]) - 1


def box_mesh(lower, upper, material):
    (lx, ly, lz), (ux, uy, uz) = lower, upper
    faces = [((0, 0, 1), [(lx, ly, uz), (ux, ly, uz), (ux, uy, uz), (lx, uy, uz)]),
             ((0, 0, -1), [(ux, ly, lz), (lx, ly, lz), (lx, uy, lz), (ux, uy, lz)]),
             ((1, 0, 0), [(ux, ly, uz), (ux, ly, lz), (ux, uy, lz), (ux, uy, uz)]),
             ((-1, 0, 0), [(lx, ly, lz), (lx, ly, uz), (lx, uy, uz), (lx, uy, lz)]),
             ((0, 1, 0), [(lx, uy, uz), (ux, uy, uz), (ux, uy, lz), (lx, uy, lz)]),
             ((0, -1, 0), [(lx, ly, lz), (ux, ly, lz), (ux, ly, uz), (lx, ly, uz)])]
    positions, normals = [], []
    for normal, (a, b, c, d) in faces:
        for corner in (a, b, c, a, c, d):
            positions.extend(corner)
            normals.extend(normal)
    gltf["meshes"].append({"primitives": [{"attributes": {"POSITION": accessor(positions, "VEC3", 3, True),
                                                          "NORMAL": accessor(normals, "VEC3", 3)},
                                           "material": material}]})
    return len(gltf["meshes"]) - 1


def material(color, roughness=0.6):
    gltf["materials"].append({"pbrMetallicRoughness": {"baseColorFactor": color + [1.0], "metallicFactor": 0.0,
                                                       "roughnessFactor": roughness}})
    return len(gltf["materials"]) - 1


def node(mesh, translation):
    gltf["nodes"].append({"mesh": mesh, "translation": translation})
    gltf["scenes"][0]["nodes"].append(len(gltf["nodes"]) - 1)
    return len(gltf["nodes"]) - 1


def channel(target, path, times, values, kind, components):
    animation = gltf["animations"][0]
    animation["samplers"].append({"input": accessor(times, "SCALAR", 1, True),
                                  "output": accessor(values, kind, components), "interpolation": "LINEAR"})
    animation["channels"].append({"sampler": len(animation["samplers"]) - 1, "target": {"node": target, "path": path}})


node(box_mesh((-3, -0.05, -3), (3, 0, 3), material([0.6, 0.6, 0.6])), [0, 0, 0])
bar = node(box_mesh((-0.8, 0, -0.08), (0.8, 0.16, 0.08), material([0.9, 0.3, 0.1], 0.4)), [-0.8, 0.4, 0])
cube = node(box_mesh((-0.2, 0, -0.2), (0.2, 0.4, 0.2), material([0.1, 0.4, 0.9], 0.4)), [-3, 0, 1])
node(box_mesh((-0.1, 0, -0.1), (0.1, 1.2, 0.1), material([0.9, 0.9, 0.9])), [1.2, 0, -1])
# Two turns a second about +Y, keys every quarter turn (slerp between them is exact).
times = [0.125 * k for k in range(9)]
rotations = []
for k in range(9):
    half = 0.5 * math.radians(90 * k)
    rotations.extend([0.0, math.sin(half), 0.0, math.cos(half)])
channel(bar, "rotation", times, rotations, "VEC4", 4)
channel(cube, "translation", [0.0, 0.5], [-3, 0, 1, 3, 0, 1], "VEC3", 3)

gltf["buffers"] = [{"byteLength": len(data),
                    "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(data)).decode()}]
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "turntable.gltf"), "w") as out:
    json.dump(gltf, out, indent=1)
    out.write("\n")
