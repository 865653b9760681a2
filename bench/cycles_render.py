# Renders a glTF file with Blender's Cycles on the CPU the way compare_cycles.sh
# needs it, and prints the render time. Run by Blender, not Python:
#
#   blender -b --factory-startup --python bench/cycles_render.py -- MODEL OUT.png W H SPP BOUNCES THREADS \
#           PX PY PZ TX TY TZ VFOV
#
# Positions are glTF coordinates (+Y up); the importer maps glTF (x, y, z) to
# Blender (x, -z, y), so the camera is mapped the same way here.
import math
import sys
import time

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses numpy.bool (removed in numpy 1.24)

import bpy  # noqa: E402
from mathutils import Vector  # noqa: E402


def blender_from_gltf(x, y, z):
    return Vector((x, -z, y))


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    model, out = args[0], args[1]
    width, height, spp, bounces, threads = (int(a) for a in args[2:7])
    px, py, pz, tx, ty, tz, vfov = (float(a) for a in args[7:14])

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=model)
    scene = bpy.context.scene
    # Only the model's meshes: drop imported cameras and lights.
    for obj in list(scene.objects):
        if obj.type in {"CAMERA", "LIGHT"}:
            bpy.data.objects.remove(obj, do_unlink=True)

    camera_data = bpy.data.cameras.new("bench")
    camera_data.sensor_fit = "VERTICAL"
    camera_data.angle = math.radians(vfov)  # with a vertical sensor fit: the vertical field of view
    camera_data.clip_start = 0.01
    camera_data.clip_end = 1.0e6
    camera = bpy.data.objects.new("bench", camera_data)
    scene.collection.objects.link(camera)
    position = blender_from_gltf(px, py, pz)
    target = blender_from_gltf(tx, ty, tz)
    camera.location = position
    camera.rotation_euler = (target - position).to_track_quat("-Z", "Y").to_euler()  # looks down -Z, +Y towards +Z up
    scene.camera = camera

    world = bpy.data.worlds.new("white")
    world.use_nodes = True
    background = world.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    background.inputs["Strength"].default_value = 1.0
    scene.world = world

    render = scene.render
    render.engine = "CYCLES"
    render.resolution_x, render.resolution_y, render.resolution_percentage = width, height, 100
    render.threads_mode = "FIXED"
    render.threads = threads
    render.film_transparent = False
    scene.view_settings.view_transform = "Standard"  # not Filmic: camanim writes with --tonemap none
    scene.view_settings.look = "None"

    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.samples = spp
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    cycles.max_bounces = bounces
    cycles.diffuse_bounces = cycles.glossy_bounces = cycles.transmission_bounces = bounces
    cycles.volume_bounces = cycles.transparent_max_bounces = bounces
    cycles.sample_clamp_direct = 0.0
    cycles.sample_clamp_indirect = 0.0  # camanim does not clamp unless --clamp is given
    cycles.seed = 0

    # One untimed 1-spp render loads everything; the timed one is the real render
    # (Cycles rebuilds its BVH per render in background mode, so that is included).
    cycles.samples = 1
    bpy.ops.render.render()
    cycles.samples = spp
    start = time.perf_counter()
    bpy.ops.render.render()
    seconds = time.perf_counter() - start
    bpy.data.images["Render Result"].save_render(out)
    print(f"CYCLES_RENDER_SECONDS {seconds:.4f}", flush=True)


main()
