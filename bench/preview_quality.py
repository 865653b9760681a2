#!/usr/bin/python3
"""Preview frames against a high-spp reference: per frame, the mean's relative
difference and the MSE of linear RGB clamped to [0, 2] (unclamped means swing
with single fireflies), as docs/performance.md reports them; and, with
--temporal, the mean absolute change between consecutive frames of a sequence
(shimmer on a still camera shows as change where the reference has none).

  preview_quality.py REF_PATTERN TEST_PATTERN [TEST_PATTERN...] --frames 0,72,144
  preview_quality.py --temporal PATTERN --frames 10,11,12

Patterns hold #### for the frame number (EXR or PNG). Uses Debian's
python3-openimageio and python3-numpy.
"""
import argparse
import sys

import numpy
import OpenImageIO as oiio


def load(pattern, frame):
    path = pattern.replace("####", f"{frame:04d}")
    image = oiio.ImageInput.open(path)
    if image is None:
        sys.exit(f"preview_quality.py: {path}: {oiio.geterror()}")
    pixels = image.read_image(format="float")
    image.close()
    return numpy.clip(pixels[:, :, :3].astype(numpy.float64), 0.0, 2.0)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("patterns", nargs="+")
    parser.add_argument("--frames", required=True)
    parser.add_argument("--temporal", action="store_true")
    args = parser.parse_args()
    frames = [int(f) for f in args.frames.split(",")]
    if args.temporal:
        for pattern in args.patterns:
            images = [load(pattern, f) for f in frames]
            changes = [numpy.abs(b - a).mean() for a, b in zip(images, images[1:])]
            print(f"{pattern}: mean |frame change| " + " ".join(f"{c:.5f}" for c in changes))
        return
    reference, tests = args.patterns[0], args.patterns[1:]
    print("frame " + " ".join(f"| mean {i} | MSE {i}" for i in range(len(tests))))
    for frame in frames:
        ref = load(reference, frame)
        row = [str(frame)]
        for pattern in tests:
            test = load(pattern, frame)
            row.append(f"{(test.mean() / ref.mean() - 1.0) * 100:+.2f}%")
            row.append(f"{((test - ref) ** 2).mean():.5f}")
        print(" | ".join(row))


if __name__ == "__main__":
    main()
