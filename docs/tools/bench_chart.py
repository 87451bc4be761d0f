#!/usr/bin/env python3
"""Per-pass cost of one or more `medusa bench --json` runs as an SVG bar chart.

    docs/tools/bench_chart.py OUT.svg [--title=TEXT] LABEL=RUN.json[,RUN.json...] [LABEL=...]

Each label gets one bar per pass group, the median over its runs of each pass's GPU median,
summed over the passes of the group. Groups: a pass's name up to the first '/', with the skin's
blur steps (skin-blur<i>-h/-v) as one group "skin-blur (12 passes)" per surface folded together,
and the key light's shadow passes (shadow, shadow-still, shadow-copy) as one group "shadow".
Python's standard library only; convert to PNG with ImageMagick (`convert OUT.svg OUT.png`).
"""
import collections
import json
import re
import statistics
import sys

COLOURS = ["#9a9a9a", "#d0603a", "#3a7bd0", "#4aa05a"]


def group_of(name):
    base = name.split("/")[0]
    if re.fullmatch(r"skin-blur\d-[hv]", base):
        return "skin-blur (all steps)"
    if base in ("shadow-still", "shadow-copy"):
        return "shadow"
    return base


def load(paths):
    per_pass = collections.defaultdict(list)
    for path in paths:
        with open(path) as f:
            for p in json.load(f)["passes"]:
                per_pass[p["name"]].append(p["gpu_ms_median"])
    groups = collections.Counter()
    for name, values in per_pass.items():
        groups[group_of(name)] += statistics.median(values)
    return groups


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    title = "GPU ms per frame, by pass (median of runs)"
    series = []
    for arg in sys.argv[2:]:
        if arg.startswith("--title="):
            title = arg[len("--title="):]
            continue
        label, _, files = arg.partition("=")
        series.append((label, load(files.split(","))))
    names = sorted({g for _, s in series for g in s}, key=lambda g: -max(s.get(g, 0.0) for _, s in series))
    names = [n for n in names if max(s.get(n, 0.0) for _, s in series) >= 1.0]
    top = max(s.get(n, 0.0) for _, s in series for n in names)
    bar, gap, left, width = 12, 10, 190, 520
    row = bar * len(series) + gap
    height = 40 + row * len(names) + 20 * len(series) + 20
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{left + width + 90}" height="{height}" '
           'font-family="DejaVu Sans, sans-serif" font-size="12">',
           f'<rect width="100%" height="100%" fill="white"/>',
           f'<text x="10" y="20" font-size="13">{title}</text>']
    for i, name in enumerate(names):
        y = 34 + i * row
        svg.append(f'<text x="{left - 8}" y="{y + bar * len(series) / 2 + 4}" text-anchor="end">{name}</text>')
        for k, (label, s) in enumerate(series):
            v = s.get(name, 0.0)
            w = width * v / top
            yy = y + k * bar
            svg.append(f'<rect x="{left}" y="{yy}" width="{w:.1f}" height="{bar - 2}" fill="{COLOURS[k % 4]}"/>')
            svg.append(f'<text x="{left + w + 4:.1f}" y="{yy + bar - 3}" font-size="10">{v:.1f}</text>')
    y = 40 + row * len(names)
    for k, (label, s) in enumerate(series):
        total = sum(s.values())
        svg.append(f'<rect x="{left}" y="{y + k * 20}" width="14" height="12" fill="{COLOURS[k % 4]}"/>')
        svg.append(f'<text x="{left + 20}" y="{y + k * 20 + 11}">{label}: all passes {total:.1f} ms</text>')
    svg.append("</svg>")
    with open(out, "w") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
