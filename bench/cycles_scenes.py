# The Cycles side of bench/cycles_scenes.sh: imports one glTF file once, then
# renders a list of jobs with Cycles on the CPU and writes each as a linear EXR.
# Run by Blender, not Python:
#
#   blender -b --factory-startup --python bench/cycles_scenes.py -- MODEL OUTDIR W H BOUNCES THREADS \
#           PX PY PZ TX TY TZ VFOV WORLD KEEP_LIGHTS JOB...
#
# A JOB is NAME:SPP:THRESHOLD[:MIN_SPP]; THRESHOLD 0 renders SPP samples everywhere,
# above 0 turns on Cycles' adaptive sampling with that noise threshold, SPP as its
# maximum and MIN_SPP as adaptive_min_samples (0 or none: Cycles' automatic minimum). Prints "CYCLES_JOB NAME SECONDS" per job, and first the seconds of a
# 1-spp render as "CYCLES_ONE_SAMPLE SECONDS". WORLD is the strength of a
# white world. KEEP_LIGHTS 1 keeps the file's KHR_lights_punctual lights, set to
# camanim's units (point: 4 pi I watts, sun: its illuminance as W/m^2, no radius).
# Denoising and clamping are off; the view transform is Standard.
import json
import math
import os
import struct
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_scene  # noqa: E402

import bpy  # noqa: E402


def gltf_lights(model):
    with open(model, "rb") as f:
        data = f.read()
    if data[:4] == b"glTF":
        data = data[20:20 + struct.unpack("<I", data[12:16])[0]]
    document = json.loads(data)
    return document.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])


def match_lights(scene, model):
    """Sets the imported lights' power in camanim's units (the importer converts to photometric watts)."""
    by_name = {light.get("name", ""): light for light in gltf_lights(model)}
    for obj in scene.objects:
        if obj.type != "LIGHT":
            continue
        source = by_name.get(obj.data.name) or by_name.get(obj.name)
        if source is None:
            continue
        intensity = float(source.get("intensity", 1.0))
        obj.data.color = source.get("color", [1.0, 1.0, 1.0])[:3]
        if obj.data.type == "SUN":
            obj.data.energy = intensity
            obj.data.angle = 0.0
        else:
            obj.data.energy = 4.0 * math.pi * intensity
            obj.data.shadow_soft_size = 0.0


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    model, outdir = args[0], args[1]
    width, height, bounces, threads = (int(a) for a in args[2:6])
    px, py, pz, tx, ty, tz, vfov, world_strength = (float(a) for a in args[6:14])
    keep_lights = args[14] == "1"
    jobs = [(job.split(":") + ["0"])[:4] for job in args[15:]]

    scene = blender_scene.import_model(model, keep_lights)
    if keep_lights:
        match_lights(scene, model)
    blender_scene.add_camera(scene, (px, py, pz), (tx, ty, tz), vfov)
    blender_scene.set_white_world(scene, world_strength)
    cycles = blender_scene.set_cycles(scene, width, height, threads, bounces)
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"

    # An untimed 1-spp render loads everything first; a timed one then measures
    # the fixed cost of every render (scene sync, BVH build), which camanim pays once per run.
    cycles.samples = 1
    cycles.use_adaptive_sampling = False
    bpy.ops.render.render()
    start = time.perf_counter()
    bpy.ops.render.render()
    print(f"CYCLES_ONE_SAMPLE {time.perf_counter() - start:.4f}", flush=True)
    for name, spp, threshold, min_spp in jobs:
        cycles.samples = int(spp)
        cycles.use_adaptive_sampling = float(threshold) > 0.0
        if cycles.use_adaptive_sampling:
            cycles.adaptive_threshold = float(threshold)
            cycles.adaptive_min_samples = int(min_spp)  # the script gives camanim's --min-spp
        start = time.perf_counter()
        bpy.ops.render.render()
        seconds = time.perf_counter() - start
        bpy.data.images["Render Result"].save_render(f"{outdir}/{name}.exr")
        print(f"CYCLES_JOB {name} {seconds:.4f}", flush=True)


main()
