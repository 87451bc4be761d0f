#!/usr/bin/env python3
"""Skin cost of the two diffusion methods against the skin's size on screen (docs/skin.md).

Moves the camera of a scene towards its first skin surface so that the surface's bounding sphere
is D pixels across (the quantity the automatic skinDetailScale is made from), for each D, and runs
`medusa bench` once per method. Prints a markdown table and writes a chart (SVG, and PNG where
ImageMagick's `convert` exists) and the measured rows (OUT.json, which --replot draws again).

    docs/tools/skin_method_sweep.py --medusa build/medusa --out docs/images/skin-method-cost
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

SKIN_GROUPS = ("skin.texture-space", "skin.screen-space", "skin.composite")


def bench(medusa, scene, args, extra):
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "bench.json")
        command = [medusa, "bench", "--scene", scene, "--width", str(args.width), "--height", str(args.height),
                   "--sweeps", "none", "--json", out] + extra
        result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if result.returncode != 0:
            sys.exit("skin_method_sweep: %s failed:\n%s" % (" ".join(command), result.stdout[-2000:]))
        with open(out) as f:
            return json.load(f)


def first_sphere(report):
    m = re.match(r"\s*(\S+) centre \(([-\d.]+), ([-\d.]+), ([-\d.]+)\) radius ([-\d.]+)", report["bounding spheres"])
    if not m:
        sys.exit("skin_method_sweep: the bench reports no skin surface's bounding sphere")
    return m.group(1), [float(m.group(i)) for i in (2, 3, 4)], float(m.group(5))


def scene_with_camera(scene, position, target, fov):
    data = dict(scene)
    data["shots"] = [{"name": "sweep", "position": position, "target": target, "fov": fov}]
    return data


def skin_ms(result):
    return sum(g["gpu_ms"] for g in result["groups"] if g["id"] in SKIN_GROUPS)


def chart_svg(rows, width, height):
    w, h, left, right, top, bottom = 640, 400, 70, 20, 40, 50
    x_max = max(r["size"] for r in rows) * 1.05
    y_max = max(max(r["texture"], r["screen"]) for r in rows) * 1.1
    def px(x): return left + x / x_max * (w - left - right)
    def py(y): return h - bottom - y / y_max * (h - top - bottom)
    parts = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
             'font-size="12"><rect width="100%%" height="100%%" fill="white"/>' % (w, h)]
    parts.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (left, h - bottom, w - right, h - bottom))
    parts.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (left, top, left, h - bottom))
    step = 10 ** math.floor(math.log10(y_max / 2))
    y = 0.0
    while y <= y_max:
        parts.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (left, py(y), w - right, py(y)))
        parts.append('<text x="%d" y="%.1f" text-anchor="end">%g</text>' % (left - 6, py(y) + 4, y))
        y += step if y_max / step < 12 else 2 * step
    for r in rows:
        parts.append('<text x="%.1f" y="%d" text-anchor="middle">%d</text>' % (px(r["size"]), h - bottom + 18, r["size"]))
    parts.append('<text x="%d" y="%d" text-anchor="middle">skin bounding sphere on screen, px across (frame %dx%d)</text>'
                 % ((left + w - right) / 2, h - 10, width, height))
    parts.append('<text x="%d" y="%d" text-anchor="start">GPU ms, all skin passes</text>' % (left - 60, top - 12))
    for key, colour, label in (("texture", "#c0392b", "texture space (automatic skinDetailScale)"),
                               ("screen", "#2471a3", "screen space")):
        points = " ".join("%.1f,%.1f" % (px(r["size"]), py(r[key])) for r in rows)
        parts.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="2"/>' % (points, colour))
        for r in rows:
            parts.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (px(r["size"]), py(r[key]), colour))
        y_label = top + (14 if key == "texture" else 30)
        parts.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="2"/>'
                     % (left + 16, y_label - 4, left + 40, y_label - 4, colour))
        parts.append('<text x="%d" y="%d">%s</text>' % (left + 46, y_label, label))
    parts.append("</svg>")
    return "\n".join(parts)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--medusa", default="build/medusa")
    parser.add_argument("--scene", default="scenes/skin-demo.json")
    parser.add_argument("--sizes", default="100,150,200,300,400,500,700,1000")
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--width", type=int, default=1280)
    parser.add_argument("--height", type=int, default=720)
    parser.add_argument("--out", default="skin-method-cost", help="chart file name without extension")
    parser.add_argument("--replot", action="store_true", help="draw the chart again from OUT.json, measuring nothing")
    args = parser.parse_args()
    if args.replot:
        with open(args.out + ".json") as f:
            write_chart(json.load(f)["rows"], args)
        return

    with open(args.scene) as f:
        scene = json.load(f)
    probe = bench(args.medusa, args.scene, args, ["--frames", "1", "--warmup", "0"])
    name, centre, radius = first_sphere(probe["reports"]["skin"])
    shot = scene["shots"][0]
    direction = [p - c for p, c in zip(shot["position"], centre)]
    length = math.sqrt(sum(d * d for d in direction))
    direction = [d / length for d in direction]
    focal = 0.5 * args.height / math.tan(math.radians(shot["fov"]) / 2)

    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for size in [int(s) for s in args.sizes.split(",")]:
            distance = radius * math.sqrt(1.0 + (focal / (0.5 * size)) ** 2)
            position = [c + d * distance for c, d in zip(centre, direction)]
            path = os.path.join(folder, "sweep.json")
            with open(path, "w") as f:
                json.dump(scene_with_camera(scene, position, centre, shot["fov"]), f)
            row = {"size": size, "distance": distance}
            for method in ("texture", "screen"):
                result = bench(args.medusa, path, args,
                               ["--frames", str(args.frames), "--warmup", "1", "--skin-method", method])
                row[method] = skin_ms(result)
                if method == "texture":
                    row["scale"] = result["reports"]["skin"]["skinDetailScale"]
            rows.append(row)
            print("size %4d px: texture %8.1f ms (skinDetailScale %s), screen %8.1f ms" %
                  (size, row["texture"], row["scale"], row["screen"]), file=sys.stderr)

    print("Device: %s; %s, surface '%s' (bounding radius %.4f), frame %dx%d, %d frames each\n" %
          (probe["device"], args.scene, name, radius, args.width, args.height, args.frames))
    print("| size (px) | skinDetailScale | texture (ms) | screen (ms) | screen / texture |")
    print("| --- | --- | --- | --- | --- |")
    for r in rows:
        print("| %d | %s | %.1f | %.1f | %.2f |" % (r["size"], r["scale"], r["texture"], r["screen"],
                                                   r["screen"] / r["texture"]))
    with open(args.out + ".json", "w") as f:
        json.dump({"device": probe["device"], "scene": args.scene, "rows": rows}, f, indent=1)
    write_chart(rows, args)


def write_chart(rows, args):
    with open(args.out + ".svg", "w") as f:
        f.write(chart_svg(rows, args.width, args.height))
    if shutil.which("convert"):
        subprocess.run(["convert", args.out + ".svg", args.out + ".png"], check=True)


if __name__ == "__main__":
    main()
