# The Cycles side of bench/cycles_scenes.sh: imports one glTF file once, then
# renders a list of jobs with Cycles on the CPU and writes each as a linear EXR.
# Run by Blender, not Python:
#
#   blender -b --factory-startup --python bench/cycles_scenes.py -- MODEL OUTDIR W H BOUNCES THREADS \
#           PX PY PZ TX TY TZ VFOV WORLD KEEP_LIGHTS JOB...
#
# A JOB is NAME:SPP:THRESHOLD; THRESHOLD 0 renders SPP samples everywhere, above
# 0 turns on Cycles' adaptive sampling with that noise threshold and SPP as its
# maximum. Prints "CYCLES_JOB NAME SECONDS" per job, and first the seconds of a
# 1-spp render as "CYCLES_ONE_SAMPLE SECONDS". WORLD is the strength of a
# white world. KEEP_LIGHTS 1 keeps the file's KHR_lights_punctual lights, set to
# camanim's units (point: 4 pi I watts, sun: its illuminance as W/m^2, no radius).
# Denoising and clamping are off; the view transform is Standard.
import json
import math
import struct
import sys
import time

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses numpy.bool (removed in numpy 1.24)

import bpy  # noqa: E402
from mathutils import Vector  # noqa: E402


def blender_from_gltf(x, y, z):
    return Vector((x, -z, y))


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
    jobs = [job.split(":") for job in args[15:]]

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=model)
    scene = bpy.context.scene
    for obj in list(scene.objects):
        if obj.type == "CAMERA" or (obj.type == "LIGHT" and not keep_lights):
            bpy.data.objects.remove(obj, do_unlink=True)
    if keep_lights:
        match_lights(scene, model)

    camera_data = bpy.data.cameras.new("bench")
    camera_data.sensor_fit = "VERTICAL"
    camera_data.angle = math.radians(vfov)
    camera_data.clip_start = 0.01
    camera_data.clip_end = 1.0e6
    camera = bpy.data.objects.new("bench", camera_data)
    scene.collection.objects.link(camera)
    position = blender_from_gltf(px, py, pz)
    target = blender_from_gltf(tx, ty, tz)
    camera.location = position
    camera.rotation_euler = (target - position).to_track_quat("-Z", "Y").to_euler()
    scene.camera = camera

    world = bpy.data.worlds.new("white")
    world.use_nodes = True
    background = world.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    background.inputs["Strength"].default_value = world_strength
    scene.world = world

    render = scene.render
    render.engine = "CYCLES"
    render.resolution_x, render.resolution_y, render.resolution_percentage = width, height, 100
    render.threads_mode = "FIXED"
    render.threads = threads
    render.film_transparent = False
    render.image_settings.file_format = "OPEN_EXR"
    render.image_settings.color_depth = "32"
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"

    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.use_denoising = False
    cycles.max_bounces = bounces
    cycles.diffuse_bounces = cycles.glossy_bounces = cycles.transmission_bounces = bounces
    cycles.volume_bounces = cycles.transparent_max_bounces = bounces
    cycles.sample_clamp_direct = 0.0
    cycles.sample_clamp_indirect = 0.0
    cycles.seed = 0

    # An untimed 1-spp render loads everything first; a timed one then measures
    # the fixed cost of every render (scene sync, BVH build), which camanim pays once per run.
    cycles.samples = 1
    cycles.use_adaptive_sampling = False
    bpy.ops.render.render()
    start = time.perf_counter()
    bpy.ops.render.render()
    print(f"CYCLES_ONE_SAMPLE {time.perf_counter() - start:.4f}", flush=True)
    for name, spp, threshold in jobs:
        cycles.samples = int(spp)
        cycles.use_adaptive_sampling = float(threshold) > 0.0
        if cycles.use_adaptive_sampling:
            cycles.adaptive_threshold = float(threshold)
            cycles.adaptive_min_samples = 0  # automatic, as camanim's --min-spp 0
        start = time.perf_counter()
        bpy.ops.render.render()
        seconds = time.perf_counter() - start
        bpy.data.images["Render Result"].save_render(f"{outdir}/{name}.exr")
        print(f"CYCLES_JOB {name} {seconds:.4f}", flush=True)


main()
