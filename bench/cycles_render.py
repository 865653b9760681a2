# Renders a glTF file with Blender's Cycles on the CPU the way compare_cycles.sh
# needs it, and prints the render time. Run by Blender, not Python:
#
#   blender -b --factory-startup --python bench/cycles_render.py -- MODEL OUT.png W H SPP BOUNCES THREADS \
#           PX PY PZ TX TY TZ VFOV
#
# Positions are glTF coordinates (+Y up); bench/blender_scene.py maps them.
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_scene  # noqa: E402

import bpy  # noqa: E402


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    model, out = args[0], args[1]
    width, height, spp, bounces, threads = (int(a) for a in args[2:7])
    px, py, pz, tx, ty, tz, vfov = (float(a) for a in args[7:14])

    scene = blender_scene.import_model(model)  # only the model's meshes: its cameras and lights are dropped
    blender_scene.add_camera(scene, (px, py, pz), (tx, ty, tz), vfov)
    blender_scene.set_white_world(scene, 1.0)
    cycles = blender_scene.set_cycles(scene, width, height, threads, bounces)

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
