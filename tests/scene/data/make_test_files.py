#!/usr/bin/env python3
"""Writes the small hand-made glTF and PNG files used by tests/scene.

Run from any directory: python3 tests/scene/data/make_test_files.py
Uses only the standard library; the outputs are committed, so this script
only documents (and can regenerate) exactly what they contain.
"""
import base64, json, math, os, struct, zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def data_uri(blob, mime="application/octet-stream"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(blob).decode())


class Builder:
    """Accumulates one buffer with 4-byte aligned bufferViews."""

    def __init__(self):
        self.blob = b""
        self.views = []
        self.accessors = []

    def view(self, data, stride=None):
        while len(self.blob) % 4:
            self.blob += b"\0"
        v = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data)}
        if stride:
            v["byteStride"] = stride
        self.blob += data
        self.views.append(v)
        return len(self.views) - 1

    def accessor(self, view, ctype, count, type_, **extra):
        a = {"componentType": ctype, "count": count, "type": type_}
        if view is not None:
            a["bufferView"] = view
        a.update(extra)
        self.accessors.append(a)
        return len(self.accessors) - 1

    def floats(self, values, type_, n, **extra):
        return self.accessor(self.view(struct.pack("<%df" % len(values), *values)), 5126,
                             len(values) // n, type_, **extra)

    def gltf(self, **body):
        doc = {"asset": {"version": "2.0", "generator": "camanim tests/scene/data/make_test_files.py"}}
        doc.update(body)
        doc["buffers"] = [{"byteLength": len(self.blob), "uri": data_uri(self.blob)}]
        doc["bufferViews"] = self.views
        doc["accessors"] = self.accessors
        return doc


def write(name, doc):
    with open(os.path.join(HERE, name), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def png(width, height, color_type, bit_depth, rows):
    """rows: list of bytes per scanline (without filter byte)."""
    raw = b"".join(b"\0" + r for r in rows)
    def chunk(t, body):
        return struct.pack(">I", len(body)) + t + body + struct.pack(">I", zlib.crc32(t + body))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


# --- PNGs for the image decoder -------------------------------------------
# rgba8.png: 2x2, row 0 = red (255,0,0,255), green (0,255,0,128); row 1 = blue (0,0,255,255), white (255,255,255,0)
RGBA8 = png(2, 2, 6, 8, [bytes([255, 0, 0, 255, 0, 255, 0, 128]), bytes([0, 0, 255, 255, 255, 255, 255, 0])])
# grey8.png: 2x1 grey 10, 200
GREY8 = png(2, 1, 0, 8, [bytes([10, 200])])
# grey_alpha8.png: 1x1 grey 100, alpha 50
GREY_ALPHA8 = png(1, 1, 4, 8, [bytes([100, 50])])
# rgb16.png: 1x1 RGB 16-bit (65535, 32896, 0) -> 8-bit (255, 128, 0)
RGB16 = png(1, 1, 2, 16, [struct.pack(">HHH", 65535, 32896, 0)])
for name, blob in [("rgba8.png", RGBA8), ("grey8.png", GREY8), ("grey_alpha8.png", GREY_ALPHA8), ("rgb16.png", RGB16)]:
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(blob)

TRIANGLE = [0, 0, 0, 1, 0, 0, 0, 1, 0]

# --- hierarchy.gltf: TRS vs matrix, shared mesh, child composition --------
b = Builder()
pos = b.floats(TRIANGLE, "VEC3", 3, min=[0, 0, 0], max=[1, 1, 0])
s = math.sqrt(0.5)
# node 0: T(1,2,3) * R(90 deg about +Y) * S(2)  ==  node 1's matrix (column-major)
matrix = [0, 0, -2, 0,  0, 2, 0, 0,  2, 0, 0, 0,  1, 2, 3, 1]
write("hierarchy.gltf", b.gltf(
    scene=0,
    scenes=[{"nodes": [0, 1]}],
    nodes=[
        {"name": "trs", "mesh": 0, "translation": [1, 2, 3], "rotation": [0, s, 0, s], "scale": [2, 2, 2], "children": [2]},
        {"name": "matrix", "mesh": 0, "matrix": matrix},
        {"name": "child", "mesh": 0, "translation": [0, 0, 1]},
    ],
    meshes=[{"name": "tri", "primitives": [{"attributes": {"POSITION": pos}}]}]))

# --- topology.gltf: strip, fan, and skipped lines/points ---------------------
b = Builder()
strip_pos = b.floats([0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0], "VEC3", 3)
fan_pos = b.floats([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0], "VEC3", 3)
fan_idx = b.accessor(b.view(struct.pack("<5H", 0, 1, 2, 3, 4)), 5123, 5, "SCALAR")
write("topology.gltf", b.gltf(
    scenes=[{"nodes": [0]}],
    nodes=[{"mesh": 0}],
    meshes=[{"primitives": [
        {"attributes": {"POSITION": strip_pos}, "mode": 5},
        {"attributes": {"POSITION": fan_pos}, "indices": fan_idx, "mode": 6},
        {"attributes": {"POSITION": strip_pos}, "mode": 1},
        {"attributes": {"POSITION": strip_pos}, "mode": 0},
    ]}]))

# --- attributes.gltf: sparse positions, normalized texcoords/colours, stride ---
b = Builder()
base = b.view(struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0))
sparse_idx = b.view(struct.pack("<2H", 2, 0))
sparse_val = b.view(struct.pack("<6f", 0, 5, 0, -1, -1, 0))
pos = b.accessor(base, 5126, 3, "VEC3", sparse={
    "count": 2, "indices": {"bufferView": sparse_idx, "componentType": 5123},
    "values": {"bufferView": sparse_val}})
# sparse-only accessor (no bufferView): zeros except element 1
zeros_idx = b.view(bytes([1]))
zeros_val = b.view(struct.pack("<2f", 0.25, 0.75))
uv1 = b.accessor(None, 5126, 3, "VEC2", sparse={
    "count": 1, "indices": {"bufferView": zeros_idx, "componentType": 5121},
    "values": {"bufferView": zeros_val}})
# TEXCOORD_0 normalized ubyte in an interleaved view with stride 4
uv0 = b.accessor(b.view(bytes([0, 255, 9, 9, 255, 0, 9, 9, 51, 102, 9, 9]), stride=4), 5121, 3, "VEC2", normalized=True)
# COLOR_0 normalized ushort VEC3 (stride 8 for 4-byte alignment)
col = b.accessor(b.view(struct.pack("<4H4H4H", 65535, 0, 0, 0, 0, 65535, 0, 0, 0, 0, 65535, 0), stride=8),
                 5123, 3, "VEC3", normalized=True)
idx = b.accessor(b.view(struct.pack("<3B", 0, 1, 2)), 5121, 3, "SCALAR")
write("attributes.gltf", b.gltf(
    scenes=[{"nodes": [0]}],
    nodes=[{"mesh": 0}],
    meshes=[{"primitives": [{"attributes": {"POSITION": pos, "TEXCOORD_0": uv0, "TEXCOORD_1": uv1, "COLOR_0": col},
                             "indices": idx}]}]))

# --- normals.gltf: computed area-weighted normals, mirrored instance ------------
# Two triangles sharing edge v0-v1 (along +X): (v0, v1, v2) in the z=0 plane (area 1,
# normal +Z) and (v0, v3, v1) in the y=0 plane (area 3, normal +Y). Area weighting gives
# the shared vertices normalize(1 * (0,0,1) + 3 * (0,1,0)) = (0, 0.9486833, 0.3162278).
b = Builder()
pos = b.floats([0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 3], "VEC3", 3)
idx = b.accessor(b.view(struct.pack("<6H", 0, 1, 2, 0, 3, 1)), 5123, 6, "SCALAR")
write("normals.gltf", b.gltf(
    scenes=[{"nodes": [0, 1]}],
    nodes=[{"name": "plain", "mesh": 0}, {"name": "mirror", "mesh": 0, "scale": [-1, 1, 1]}],
    meshes=[{"primitives": [{"attributes": {"POSITION": pos}, "indices": idx}]}]))

# --- features.gltf: materials, texture transform, lights, cameras ---------------
b = Builder()
pos = b.floats(TRIANGLE, "VEC3", 3)
uv = b.floats([0, 0, 1, 0, 0, 1], "VEC2", 2)
img_view = b.view(RGBA8)
write("features.gltf", b.gltf(
    extensionsUsed=["KHR_lights_punctual", "KHR_texture_transform", "KHR_materials_emissive_strength"],
    extensions={"KHR_lights_punctual": {"lights": [
        {"type": "directional", "color": [1, 0.5, 0.25], "intensity": 3},
        {"type": "spot", "intensity": 10, "range": 20, "spot": {"innerConeAngle": 0.1, "outerConeAngle": 0.5}},
        {"type": "point", "intensity": 5}]}},
    scenes=[{"nodes": [0, 1, 2, 3, 4]}],
    nodes=[
        {"mesh": 0},
        {"name": "sun", "rotation": [-s, 0, 0, s], "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "spot", "translation": [0, 4, 0], "extensions": {"KHR_lights_punctual": {"light": 1}}},
        {"name": "cam", "translation": [0, 1, 5], "rotation": [0, s, 0, s], "camera": 0, "children": [5]},
        {"name": "ortho", "camera": 1},
        {"name": "bulb", "translation": [1, 0, 0], "extensions": {"KHR_lights_punctual": {"light": 2}}},
    ],
    cameras=[{"name": "persp", "type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1, "aspectRatio": 1.5}},
             {"name": "top", "type": "orthographic", "orthographic": {"xmag": 2, "ymag": 1, "znear": 0, "zfar": 10}}],
    images=[{"bufferView": img_view, "mimeType": "image/png"}, {"uri": "rgba8.png"}],
    samplers=[{"magFilter": 9728, "minFilter": 9986, "wrapS": 33071, "wrapT": 33648}],
    textures=[{"source": 0, "sampler": 0}, {"source": 1}],
    materials=[{
        "name": "all",
        "pbrMetallicRoughness": {
            "baseColorFactor": [0.5, 0.25, 1, 0.75], "metallicFactor": 0.2, "roughnessFactor": 0.7,
            "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {
                "offset": [0.5, 0.25], "rotation": 0.3, "scale": [2, 3], "texCoord": 1}}},
            "metallicRoughnessTexture": {"index": 1, "texCoord": 1}},
        "normalTexture": {"index": 1, "scale": 0.5},
        "occlusionTexture": {"index": 0, "strength": 0.25},
        "emissiveTexture": {"index": 1},
        "emissiveFactor": [1, 0.5, 0],
        "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}},
        "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": True}],
    meshes=[{"primitives": [{"attributes": {"POSITION": pos, "TEXCOORD_0": uv, "TEXCOORD_1": uv}, "material": 0}]}]))

# --- missing_texture.gltf: an external image that does not exist -----------------
b = Builder()
pos = b.floats(TRIANGLE, "VEC3", 3)
write("missing_texture.gltf", b.gltf(
    scenes=[{"nodes": [0]}], nodes=[{"mesh": 0}],
    images=[{"uri": "does-not-exist.png"}], textures=[{"source": 0}],
    materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
    meshes=[{"primitives": [{"attributes": {"POSITION": pos}, "material": 0}]}]))

# --- broken files, one defect each ------------------------------------------------
def one_triangle(**overrides):
    b = Builder()
    p = b.floats(TRIANGLE, "VEC3", 3)
    i = b.accessor(b.view(struct.pack("<3H2x", 0, 1, 2)), 5123, 3, "SCALAR")
    doc = b.gltf(scenes=[{"nodes": [0]}], nodes=[{"mesh": 0}],
                 meshes=[{"primitives": [{"attributes": {"POSITION": p}, "indices": i}]}])
    for path, value in overrides.items():
        target = doc
        keys = path.split("/")
        for k in keys[:-1]:
            target = target[int(k)] if isinstance(target, list) else target[k]
        last = keys[-1]
        if isinstance(target, list):
            target[int(last)] = value
        else:
            target[last] = value
    return doc

def with_blob(doc, edit):
    blob = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
    doc["buffers"][0]["uri"] = data_uri(edit(blob))
    return doc

# index_out_of_range.gltf: indices (0, 1, 7) with 3 vertices (indices start at byte 36)
write("index_out_of_range.gltf", with_blob(one_triangle(), lambda blob: blob[:36] + struct.pack("<3H", 0, 1, 7) + blob[42:]))
write("accessor_overrun.gltf", one_triangle(**{"accessors/0/count": 4}))
write("bad_node_index.gltf", one_triangle(**{"scenes/0/nodes": [3]}))
doc = with_blob(one_triangle(), lambda blob: struct.pack("<f", float("nan")) + blob[4:])
write("nan_position.gltf", doc)
write("lines_only.gltf", one_triangle(**{"meshes/0/primitives/0/mode": 1}))

# --- KHR_materials_clearcoat: a factor to clamp, a factor that is not a number, a missing texture
def coated_triangle(coat):
    b = Builder()
    p = b.floats(TRIANGLE, "VEC3", 3)
    return b.gltf(extensionsUsed=["KHR_materials_clearcoat"], scenes=[{"nodes": [0]}], nodes=[{"mesh": 0}],
                  materials=[{"extensions": {"KHR_materials_clearcoat": coat}}],
                  meshes=[{"primitives": [{"attributes": {"POSITION": p}, "material": 0}]}])

write("clearcoat_clamped.gltf", coated_triangle({"clearcoatFactor": 1.5, "clearcoatRoughnessFactor": 0.25}))
write("clearcoat_not_number.gltf", coated_triangle({"clearcoatFactor": 1, "clearcoatRoughnessFactor": "smooth"}))
write("clearcoat_bad_texture.gltf", coated_triangle({"clearcoatFactor": 1, "clearcoatTexture": {"index": 3}}))
