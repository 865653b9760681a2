# Scene set-up shared by the Cycles scripts (cycles_render.py, cycles_scenes.py):
# the glTF import, the benchmark camera, a white world and Cycles' settings, so
# both render what camanim renders. Imported by scripts that Blender runs.
#
# Positions are glTF coordinates (+Y up); the importer maps glTF (x, y, z) to
# Blender (x, -z, y), so the camera is mapped the same way here.
import math

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses numpy.bool (removed in numpy 1.24)

import bpy  # noqa: E402
from mathutils import Vector  # noqa: E402


def blender_from_gltf(x, y, z):
    return Vector((x, -z, y))


def import_model(model, keep_lights=False):
    """A fresh scene holding the model's meshes (and its lights if keep_lights); its cameras are dropped."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=model)
    scene = bpy.context.scene
    for obj in list(scene.objects):
        if obj.type == "CAMERA" or (obj.type == "LIGHT" and not keep_lights):
            bpy.data.objects.remove(obj, do_unlink=True)
    return scene


def add_camera(scene, position, target, vfov_degrees):
    """A camera at position looking at target, with camanim's vertical field of view."""
    camera_data = bpy.data.cameras.new("bench")
    camera_data.sensor_fit = "VERTICAL"
    camera_data.angle = math.radians(vfov_degrees)  # with a vertical sensor fit: the vertical field of view
    camera_data.clip_start = 0.01
    camera_data.clip_end = 1.0e6
    camera = bpy.data.objects.new("bench", camera_data)
    scene.collection.objects.link(camera)
    location = blender_from_gltf(*position)
    aim = blender_from_gltf(*target)
    camera.location = location
    camera.rotation_euler = (aim - location).to_track_quat("-Z", "Y").to_euler()  # looks down -Z, +Y towards +Z up
    scene.camera = camera


def set_white_world(scene, strength):
    world = bpy.data.worlds.new("white")
    world.use_nodes = True
    background = world.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    background.inputs["Strength"].default_value = strength
    scene.world = world


def set_cycles(scene, width, height, threads, bounces):
    """Cycles on the CPU with camanim's defaults: Standard view, no denoising, no clamping."""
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
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    cycles.max_bounces = bounces
    cycles.diffuse_bounces = cycles.glossy_bounces = cycles.transmission_bounces = bounces
    cycles.volume_bounces = cycles.transparent_max_bounces = bounces
    cycles.sample_clamp_direct = 0.0
    cycles.sample_clamp_indirect = 0.0  # camanim does not clamp unless --clamp is given
    cycles.seed = 0
    return cycles
