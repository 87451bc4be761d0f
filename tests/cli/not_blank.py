#!/usr/bin/env python3
"""not_blank.py IMAGE: exit 0 when IMAGE has real content, 1 when it is blank, 2 when unreadable.

Not one flat colour: the standard deviation of luminance (the mean of R, G, B) must be above
2/255, and more than 5% of the pixels must differ from the first pixel by more than 4/255 in some
channel. OpenImageIO's oiiotool turns the image into 8-bit RGB (a binary PPM) for reading here.
"""
import math
import os
import subprocess
import sys
import tempfile


def read_ppm(path):
    """(width, height, bytes) of a binary 8-bit PPM as oiiotool writes it."""
    data = open(path, "rb").read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P6" or fields[3] != b"255":
        raise ValueError("not an 8-bit binary PPM")
    return int(fields[1]), int(fields[2]), data[pos + 1:]


def stats(width, height, rgb):
    """(luminance mean, luminance stddev, pixels differing from the first), all in 0..1 units."""
    count = width * height
    first = rgb[0:3]
    total = total2 = 0.0
    differ = 0
    for i in range(0, 3 * count, 3):
        r, g, b = rgb[i], rgb[i + 1], rgb[i + 2]
        lum = (r + g + b) / (3 * 255.0)
        total += lum
        total2 += lum * lum
        if abs(r - first[0]) > 4 or abs(g - first[1]) > 4 or abs(b - first[2]) > 4:
            differ += 1
    mean = total / count
    return mean, math.sqrt(max(0.0, total2 / count - mean * mean)), differ


def main():
    if len(sys.argv) != 2:
        print("usage: not_blank.py IMAGE", file=sys.stderr)
        return 2
    image = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        ppm = os.path.join(tmp, "rgb.ppm")
        run = subprocess.run(["oiiotool", image, "--ch", "R,G,B", "-d", "uint8", "-o", ppm],
                             capture_output=True, text=True)
        if run.returncode != 0:
            print(f"not_blank: {image}: cannot read: {run.stderr.strip()}", file=sys.stderr)
            return 2
        width, height, rgb = read_ppm(ppm)
    count = width * height
    mean, stddev, differ = stats(width, height, rgb)
    print(f"not_blank: {image}: luminance mean {mean:.3f}, stddev {stddev:.3f}, "
          f"{100.0 * differ / count:.1f}% pixels differ from the first")
    return 0 if stddev > 2.0 / 255.0 and differ > count // 20 else 1


if __name__ == "__main__":
    sys.exit(main())
