"""Blender's view of a `camanim path export --scene` file: import it with Blender's
glTF importer, render one frame through the exported camera (Workbench, transparent
film) and compare its silhouette (alpha > 0.5) with camanim's frame of the same shot.

blender -b --factory-startup --python blender_check.py -- SCENE_WITH_CAMERA.glb CAMANIM_FRAME.png FRAME FPS W H
Prints the IoU; exits 1 when it is below 0.99, 2 on setup problems.
"""
import sys

import numpy

numpy.bool = bool  # Debian 12's numpy 1.24 removed it; Blender 3.4's glTF importer still uses it

import bpy  # noqa: E402


def fail(message, code=2):
    print(f"blender_check: {message}")
    sys.stdout.flush()
    sys.exit(code)


def main():
    glb, reference, frame, fps, width, height = sys.argv[sys.argv.index("--") + 1:]
    frame, fps, width, height = int(frame), float(fps), int(width), int(height)
    scene = bpy.context.scene
    scene.render.fps = int(round(fps))
    scene.render.fps_base = scene.render.fps / fps
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    bpy.ops.import_scene.gltf(filepath=glb)
    cameras = [o for o in scene.objects if o.type == "CAMERA" and o.name.startswith("camanim camera")]
    if not cameras:
        fail("no 'camanim camera' object after import")
    camera = cameras[0]
    action = camera.animation_data.action if camera.animation_data else None
    if action is None:
        fail("the camera has no animation after import")
    first = min(point.co[0] for curve in action.fcurves for point in curve.keyframe_points)
    scene.camera = camera
    scene.frame_set(int(round(first)) + frame)

    scene.render.engine = "BLENDER_WORKBENCH"
    scene.render.film_transparent = True
    scene.render.resolution_x = width
    scene.render.resolution_y = height
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.filepath = reference + ".blender.png"
    bpy.ops.render.render(write_still=True)

    def mask(path):
        image = bpy.data.images.load(path)
        if tuple(image.size) != (width, height):
            fail(f"{path}: size {tuple(image.size)}, expected {(width, height)}")
        alpha = numpy.array(image.pixels[:], dtype=numpy.float32).reshape(height, width, 4)[:, :, 3]
        return alpha > 0.5

    ours, theirs = mask(reference), mask(scene.render.filepath)
    union = numpy.logical_or(ours, theirs).sum()
    iou = numpy.logical_and(ours, theirs).sum() / union if union else 1.0
    coverage = ours.mean()
    print(f"blender_check: frame {frame} at Blender frame {int(round(first)) + frame}: silhouette IoU {iou:.5f} "
          f"(camanim covers {coverage:.1%} of the frame)")
    sys.stdout.flush()
    if coverage < 0.05 or coverage > 0.95:
        fail("the frame is nearly empty or nearly full: a silhouette check needs edges")
    sys.exit(0 if iou >= 0.99 else 1)


try:
    main()
except SystemExit:
    raise
except Exception as error:  # any Blender or import failure is a failed check, not a crash
    fail(f"{type(error).__name__}: {error}")
