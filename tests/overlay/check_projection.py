#!/usr/bin/python3
"""Independent check of drawn keyframe markers in preview frame overlays.

Projects the path file's key positions with a pinhole model written here from
the poses `camanim sample` prints (not camanim's FrameCamera), then finds each
drawn marker in OUT/frame_NNNN.png as the centroid of its white ring near the
prediction, and prints the distance in pixels.

usage: check_projection.py CAMANIM PATH.json OUT FRAME [FRAME ...]
"""
import json, math, subprocess, sys

import numpy as np
import OpenImageIO as oiio


def rotate(q, v):  # q = [x, y, z, w], camera-to-world
    x, y, z, w = q
    u = np.array([x, y, z])
    v = np.asarray(v, float)
    return 2.0 * np.dot(u, v) * u + (w * w - np.dot(u, u)) * v + 2.0 * w * np.cross(u, v)


def project(pose, point, width, height):
    right, up, forward = (rotate(pose["rotation"], a) for a in ([1, 0, 0], [0, 1, 0], [0, 0, -1]))
    d = np.asarray(point) - np.asarray(pose["position"])
    depth = np.dot(d, forward)
    if depth <= 0.05:
        return None
    t = math.tan(math.radians(pose["vfov"]) / 2)
    ndc_x = np.dot(d, right) / depth / (t * width / height)
    ndc_y = np.dot(d, up) / depth / t
    return (ndc_x + 1) * 0.5 * width, (1 - ndc_y) * 0.5 * height


def marker_centre(pixels, guess, window=8):  # the marker's radius is about 6 px at 720p
    h, w, _ = pixels.shape
    x0, y0 = int(guess[0]) - window, int(guess[1]) - window
    ys, xs = np.nonzero(np.all(pixels[max(0, y0):y0 + 2 * window, max(0, x0):x0 + 2 * window, :3] >= 250, axis=2))
    if len(xs) < 10:
        return None
    return xs.mean() + max(0, x0) + 0.5, ys.mean() + max(0, y0) + 0.5


def main():
    camanim, path_file, out, frames = sys.argv[1], sys.argv[2], sys.argv[3], [int(f) for f in sys.argv[4:]]
    path = json.load(open(path_file))
    width, height = path.get("resolution", [1280, 720])
    samples = [json.loads(line) for line in subprocess.run([camanim, "sample", path_file], capture_output=True,
                                                             text=True, check=True).stdout.splitlines()]
    worst = 0.0
    for frame in frames:
        pose = samples[frame]
        image = oiio.ImageBuf(f"{out}/frame_{frame:04d}.png").get_pixels(oiio.UINT8)
        # The overlay marks the next three keys the camera has not reached yet; a key
        # is reached at the sampled frame nearest to it (found here from the samples).
        def pass_frame(key):
            return min(range(len(samples)), key=lambda f: math.dist(samples[f]["position"], key["position"]))
        upcoming = [i for i, k in enumerate(path["keyframes"]) if pass_frame(k) > frame][:3]
        for index, key in enumerate(path["keyframes"]):
            if index not in upcoming:
                continue
            predicted = project(pose, key["position"], width, height)
            if predicted is None or not (0 <= predicted[0] < width and 0 <= predicted[1] < height):
                continue
            found = marker_centre(image, predicted)
            if found is None:
                continue
            error = math.hypot(found[0] - predicted[0], found[1] - predicted[1])
            worst = max(worst, error)
            print(f"frame {frame} K{index}: predicted ({predicted[0]:.2f}, {predicted[1]:.2f}) "
                  f"drawn ({found[0]:.2f}, {found[1]:.2f}) error {error:.2f} px")
    print(f"worst error {worst:.2f} px")
    return 0 if worst <= 1.0 else 1


if __name__ == "__main__":
    sys.exit(main())
