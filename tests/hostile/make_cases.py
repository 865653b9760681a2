"""Generates the hostile-input cases of issue 13 (docs/reliability.md).

Every case is a scene and a path file plus what camanim must do with them:
"error" (exit 2, one line naming the file, no output) or "either" (render, or
refuse as above). Nothing third-party is copied: the damage is generated here
from small valid files, deterministically (fixed seeds)."""
import base64
import copy
import json
import os
import random
import struct
import zlib

# --- Valid building blocks ---------------------------------------------------

def triangle_buffer():
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    indices = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    return positions + indices


def triangle_gltf(buffer=None, uri=True):
    data = triangle_buffer() if buffer is None else buffer
    gltf = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "buffers": [{"byteLength": len(data)}],
    }
    if uri:
        gltf["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    return gltf


def glb(gltf, bin_chunk=b"", version=2, length_delta=0, chunks=None):
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    bin_chunk += b"\0" * (-len(bin_chunk) % 4)
    if chunks is None:
        chunks = [(0x4E4F534A, text)] + ([(0x004E4942, bin_chunk)] if bin_chunk else [])
    body = b"".join(struct.pack("<II", len(data), kind) + data for kind, data in chunks)
    return struct.pack("<4sII", b"glTF", version, 12 + len(body) + length_delta) + body


def triangle_glb(**kw):
    gltf = triangle_gltf(uri=False)
    return glb(gltf, triangle_buffer(), **kw)


def tiny_png():
    raw = b"\0" + b"\xff\x00\x00" * 2 + b"\0" + b"\x00\xff\x00" * 2
    chunk = lambda kind, data: struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 2, 2, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def textured_gltf(mime, image_bytes):
    gltf = triangle_gltf()
    gltf["images"] = [{"uri": "data:" + mime + ";base64," + base64.b64encode(image_bytes).decode(), "mimeType": mime}]
    gltf["textures"] = [{"source": 0}]
    gltf["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    gltf["meshes"][0]["primitives"][0]["material"] = 0
    return gltf


def path_json(keys, **top):
    doc = {"fps": 24, "resolution": [16, 16]}
    doc.update(top)
    doc["keyframes"] = keys
    return doc


GOOD_KEYS = [{"time": 0, "position": [0.3, 0.3, 2], "look_at": [0.3, 0.3, 0]},
             {"time": 1, "position": [0.4, 0.3, 2], "look_at": [0.3, 0.3, 0]}]


def mutated(base, edit):
    doc = copy.deepcopy(base)
    edit(doc)
    return doc


def deep(depth, open_char="[", close_char="]"):
    return open_char * depth + close_char * depth


def damaged(data, rng, flips):
    out = bytearray(data)
    for _ in range(flips):
        at = rng.randrange(len(out))
        out[at] = rng.choice([0, 0xFF, ord('"'), ord('{'), ord(']'), ord('-'), ord('9'), rng.randrange(256)])
    return bytes(out)


# --- The cases -----------------------------------------------------------------

def scene_cases():
    """(name, scene bytes or a special kind, expect)."""
    ok = triangle_gltf()
    cases = [("valid_gltf", ok, "ok"), ("valid_glb", triangle_glb(), "ok")]
    err = lambda name, doc: cases.append((name, doc, "error"))

    # Crashes: nesting a recursive parser cannot survive.
    text = json.dumps(ok)
    err("deep_extras_arrays", text[:-1] + ', "extras": ' + deep(100000) + "}")
    err("deep_extras_objects", text[:-1] + ', "extras": ' + '{"a":' * 50000 + "0" + "}" * 50000 + "}")
    err("deep_extras_200", text[:-1] + ', "extras": ' + deep(200) + "}")
    deep_json = (text[:-1] + ', "extras": ' + deep(100000) + "}").encode()
    err("deep_glb", glb(None, chunks=[(0x4E4F534A, deep_json + b" " * (-len(deep_json) % 4))]))
    cases.append(("deep_extras_100", text[:-1] + ', "extras": ' + deep(100) + "}", "ok"))

    # GLB container rules.
    for version in (0, 1, 3, 0xFFFFFFFF):
        err("glb_version_%d" % version, triangle_glb(version=version))
    for delta in (-4, 4, 1000):
        err("glb_length_%+d" % delta, triangle_glb(length_delta=delta))
    whole = triangle_glb()
    for cut in (4, 11, 12, 19, 20, 27, 40, len(whole) // 2, len(whole) - 8, len(whole) - 1):
        err("glb_truncated_%d" % cut, whole[:cut])
    buffer = triangle_buffer()
    js = json.dumps(triangle_gltf(uri=False)).encode()
    js += b" " * (-len(js) % 4)
    err("glb_bin_first", glb(None, chunks=[(0x004E4942, buffer), (0x4E4F534A, js)]))
    err("glb_two_bin", glb(None, chunks=[(0x4E4F534A, js), (0x004E4942, buffer), (0x004E4942, b"\0" * 4)]))
    err("glb_two_json", glb(None, chunks=[(0x4E4F534A, js), (0x4E4F534A, js)]))
    cases.append(("glb_unknown_chunk", glb(None, chunks=[(0x4E4F534A, js), (0x004E4942, buffer),
                                                          (0x12345678, b"abcd")]), "ok"))
    bad_len = bytearray(whole)
    struct.pack_into("<I", bad_len, 12, 0x7FFFFFFF)
    err("glb_chunk_past_end", bytes(bad_len))
    err("glb_empty_json", glb(None, chunks=[(0x4E4F534A, b"")]))

    # Index and offset types.
    def set_(path, value):
        def edit(doc):
            target = doc
            for key in path[:-1]:
                target = target[key]
            target[path[-1]] = value
        return edit
    for name, path, value in [
            ("accessor_offset_negative", ["accessors", 0, "byteOffset"], -4),
            ("accessor_offset_float", ["accessors", 0, "byteOffset"], 0.5),
            ("accessor_offset_string", ["accessors", 0, "byteOffset"], "0"),
            ("accessor_count_zero", ["accessors", 0, "count"], 0),
            ("accessor_count_negative", ["accessors", 0, "count"], -3),
            ("accessor_count_huge", ["accessors", 0, "count"], 10**15),
            ("accessor_count_2e19", ["accessors", 0, "count"], 2 * 10**19),
            ("accessor_view_missing", ["accessors", 0, "bufferView"], 9),
            ("accessor_view_negative", ["accessors", 0, "bufferView"], -2),
            ("accessor_component_type", ["accessors", 0, "componentType"], 5127),
            ("accessor_type_bogus", ["accessors", 0, "type"], "VEC7"),
            ("children_strings", ["nodes", 0, "children"], ["1"]),
            ("children_float", ["nodes", 0, "children"], [0.5]),
            ("children_missing_node", ["nodes", 0, "children"], [7]),
            ("children_self", ["nodes", 0, "children"], [0]),
            ("node_mesh_string", ["nodes", 0, "mesh"], "0"),
            ("node_mesh_missing", ["nodes", 0, "mesh"], 3),
            ("scene_1e30", ["scene"], 1e30),
            ("scene_negative", ["scene"], -1),
            ("scene_string", ["scene"], "0"),
            ("scene_missing", ["scene"], 4),
            ("scene_nodes_float", ["scenes", 0, "nodes"], [0.0]),
            ("view_offset_past_buffer", ["bufferViews", 1, "byteOffset"], 40),
            ("view_length_past_buffer", ["bufferViews", 0, "byteLength"], 400),
            ("view_length_zero", ["bufferViews", 0, "byteLength"], 0),
            ("view_stride_small", ["bufferViews", 0, "byteStride"], 2),
            ("view_stride_large", ["bufferViews", 0, "byteStride"], 300),
            ("view_buffer_missing", ["bufferViews", 0, "buffer"], 2),
            ("buffer_length_short", ["buffers", 0, "byteLength"], 8),
            ("buffer_length_zero", ["buffers", 0, "byteLength"], 0),
            ("buffer_uri_missing_file", ["buffers", 0, "uri"], "no_such.bin"),
            ("buffer_uri_bad_base64", ["buffers", 0, "uri"], "data:application/octet-stream;base64,@@@"),
            ("mode_invalid", ["meshes", 0, "primitives", 0, "mode"], 9),
            ("attribute_string", ["meshes", 0, "primitives", 0, "attributes"], {"POSITION": "0"}),
            ("indices_missing", ["meshes", 0, "primitives", 0, "indices"], 5),
            ("material_missing", ["meshes", 0, "primitives", 0, "material"], 2),
            ("primitives_not_array", ["meshes", 0, "primitives"], {}),
            ("nodes_not_array", ["nodes"], {"0": {}}),
            ("node_not_object", ["nodes"], [3]),
            ("version_1", ["asset", "version"], "1.0"),
            ("translation_huge", ["nodes", 0, "translation"], [1e300, 0, 0]),
            ("scale_zero", ["nodes", 0, "scale"], [0, 0, 0]),
            ("matrix_short", ["nodes", 0, "matrix"], [1, 0, 0]),
    ]:
        err(name, mutated(ok, set_(path, value)))
    err("number_overflow", json.dumps(ok)[:-1] + ', "extras": 1e400}')
    # Ranges of primitives that are skipped, and of objects nothing uses.
    def lines_overrun(doc):
        doc["meshes"].append({"primitives": [{"attributes": {"POSITION": 2}, "mode": 1}]})
        doc["accessors"].append({"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"})
        doc["bufferViews"].append({"buffer": 0, "byteOffset": 30, "byteLength": 36})
        doc["nodes"].append({"mesh": 1})
        doc["scenes"][0]["nodes"].append(1)
    err("skipped_primitive_overrun", mutated(ok, lines_overrun))
    err("unused_view_overrun", mutated(ok, lambda d: d["bufferViews"].append({"buffer": 0, "byteOffset": 8, "byteLength": 1000})))
    err("unused_accessor_overrun", mutated(ok, lambda d: d["accessors"].append(
        {"bufferView": 1, "componentType": 5126, "count": 100, "type": "VEC3"})))
    err("accessor_offset_overrun", mutated(ok, set_(["accessors", 0, "byteOffset"], 4)))
    # Nothing to render.
    err("degenerate_point", triangle_gltf(struct.pack("<9f", 1, 1, 1, 1, 1, 1, 1, 1, 1) + struct.pack("<3H", 0, 1, 2) + b"\0\0"))
    err("degenerate_line", triangle_gltf(struct.pack("<9f", 0, 0, 0, 1, 1, 1, 2, 2, 2) + struct.pack("<3H", 0, 1, 2) + b"\0\0"))
    err("degenerate_indices", triangle_gltf(triangle_buffer()[:36] + struct.pack("<3H", 0, 0, 0) + b"\0\0"))
    err("position_overflow", triangle_gltf(struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)[:32] + b"\x00\x00\x80\x7f"
                                           + struct.pack("<3H", 0, 1, 2) + b"\0\0"))
    err("no_scenes", mutated(ok, lambda d: (d.pop("scenes"), d.pop("scene"))))
    err("empty_scene", mutated(ok, set_(["scenes", 0, "nodes"], [])))
    # Images: mime type against the bytes (a warning, rendered), undecodable data (an error).
    cases.append(("png_declared_jpeg", textured_gltf("image/jpeg", tiny_png()), "ok"))
    err("jpeg_garbage", textured_gltf("image/jpeg", b"\xff\xd8\xff\xe0" + b"\0" * 40))
    err("png_truncated", textured_gltf("image/png", tiny_png()[:30]))
    err("image_huge_header", textured_gltf("image/png", tiny_png()[:16] + struct.pack(">II", 1 << 20, 1 << 20)
                                           + tiny_png()[24:]))
    # Not JSON, not a file.
    for name, data in [("empty", b""), ("null", "null"), ("array", "[]"), ("string", '"glTF"'), ("bom", "\ufeff{}"),
                       ("binary_noise", bytes(random.Random(1).randrange(256) for _ in range(512))),
                       ("nul_bytes", b"\0" * 64), ("glTF_magic_only", b"glTF")]:
        err("not_gltf_" + name, data)
    for cut in (1, 10, 50, 100, 200, 300, len(text) - 2):
        err("gltf_truncated_%d" % cut, text[:cut])
    for kind in ("fifo", "directory", "dev_zero", "missing"):
        err("special_" + kind, kind)
    err("buffer_fifo", ("buffer", "fifo"))
    err("buffer_dev_zero", ("buffer", "dev_zero"))
    err("buffer_directory", ("buffer", "directory"))
    err("buffer_outside_folder", ("buffer", "outside"))
    err("buffer_symlink_escapes", ("buffer", "symlink_out"))
    # Generated damage: every one renders or is refused cleanly.
    rng = random.Random(13)
    for i in range(40):
        cases.append(("damaged_gltf_%02d" % i, damaged(text.encode(), rng, 1 + i % 4), "either"))
    glb_bytes = triangle_glb()
    for i in range(30):
        cases.append(("damaged_glb_%02d" % i, damaged(glb_bytes, rng, 1 + i % 3), "either"))
    return cases


def path_cases():
    """(name, path bytes or a special kind, expect), rendered against the valid triangle."""
    cases = [("valid_path", path_json(GOOD_KEYS), "ok")]
    err = lambda name, doc: cases.append((name, doc, "error"))
    key = lambda t, p, **extra: dict({"time": t, "position": p, "look_at": [0.3, 0.3, 0]}, **extra)
    err("camera_1e30", path_json([key(0, [1e30, 0, 0]), key(1, [1e30, 1, 0])]))
    err("camera_1e16", path_json([key(0, [1e16, 0, 0]), key(1, [1e16, 1, 0])]))
    err("lens_1e308", path_json(GOOD_KEYS, aperture_radius=1e308, focus_distance=1e-308))
    err("focus_1e-308", path_json(GOOD_KEYS, aperture_radius=0.01, focus_distance=1e-308))
    err("look_at_denormal", path_json([{"time": 0, "position": [0, 0, 0], "look_at": [5e-324, 0, 0]}, GOOD_KEYS[1]]))
    err("look_at_nearly_position", path_json([{"time": 0, "position": [0.3, 0.3, 2], "look_at": [0.3, 0.3, 2.0000000000000004]},
                                              GOOD_KEYS[1]]))
    err("keys_1e9_apart", path_json([dict(GOOD_KEYS[0]), dict(GOOD_KEYS[1], time=1e9)]))
    err("keys_1e308", path_json([dict(GOOD_KEYS[0], time=-1e308, position=[-1e308, 0, 0]),
                                 dict(GOOD_KEYS[1], time=1e308, position=[1e308, 0, 0])]))
    err("frames_beyond_int_max", path_json([dict(GOOD_KEYS[0]), dict(GOOD_KEYS[1], time=3e6)], fps=1000))
    err("fps_1e9", path_json(GOOD_KEYS, fps=1e9))
    err("resolution_huge", path_json(GOOD_KEYS, resolution=[65536, 65536]))
    err("resolution_zero", path_json(GOOD_KEYS, resolution=[0, 16]))
    err("up_huge", path_json([dict(GOOD_KEYS[0], up=[1e300, 1, 0]), GOOD_KEYS[1]]))
    err("time_string", path_json([dict(GOOD_KEYS[0], time="0"), GOOD_KEYS[1]]))
    err("keys_not_array", path_json({}))
    err("number_overflow", '{"fps": 1e400, "keyframes": []}')
    err("deep_arrays", '{"keyframes": ' + deep(100000) + "}")
    err("deep_objects", '{"keyframes": ' + '{"a":' * 100000 + "0" + "}" * 100000 + "}")
    err("deep_65", '{"description": ' + deep(65) + ', "keyframes": []}')
    for kind in ("fifo", "directory", "dev_zero", "missing"):
        err("special_" + kind, kind)
    text = json.dumps(path_json(GOOD_KEYS))
    for cut in (1, 20, 60, len(text) - 1):
        err("truncated_%d" % cut, text[:cut])
    rng = random.Random(31)
    for i in range(30):
        cases.append(("damaged_%02d" % i, damaged(text.encode(), rng, 1 + i % 3), "either"))
    return cases


def write_case(folder, name, content):
    """Writes `content` (dict -> JSON, str, bytes or a special kind) as folder/name; returns the file."""
    os.makedirs(folder, exist_ok=True)
    target = os.path.join(folder, name)
    if isinstance(content, tuple) and content[0] == "buffer":
        # A glTF whose external buffer is a special file, or lies outside its folder.
        doc = triangle_gltf(uri=False)
        if content[1] == "outside":
            write_case(os.path.dirname(folder), name + ".outside.bin", triangle_buffer())
            doc["buffers"][0]["uri"] = "../" + name + ".outside.bin"
        elif content[1] == "symlink_out":
            outside = write_case(os.path.dirname(folder), name + ".outside.bin", triangle_buffer())
            os.symlink(outside, os.path.join(folder, name + ".bin"))
            doc["buffers"][0]["uri"] = name + ".bin"
        else:
            doc["buffers"][0]["uri"] = os.path.basename(write_case(folder, name + ".bin", content[1]))
        return write_case(folder, name + ".gltf", doc)
    if content == "fifo":
        os.mkfifo(target)
    elif content == "directory":
        os.mkdir(target)
    elif content == "dev_zero":
        os.symlink("/dev/zero", target)
    elif content == "missing":
        pass
    else:
        data = content if isinstance(content, bytes) else (
            content.encode() if isinstance(content, str) else json.dumps(content).encode())
        with open(target, "wb") as out:
            out.write(data)
    return target
