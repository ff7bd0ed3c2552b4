#!/usr/bin/env python3
"""Density-time curves of phipack-pour runs, as an SVG (no plotting library needed).

Each summary.json given holds `stages`: the filling factor when the pour, each compaction round
and each refill after it ended, with the seconds taken. Each run is one curve; Duriagina 2023's
computed filling factor of the runs' fractions is drawn as a dashed grey line.

usage: plot_stages.py OUT.svg NAME=DIR/summary.json [NAME=DIR/summary.json ...]
"""
import json
import sys

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"]


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out = argv[1]
    runs = []
    for item in argv[2:]:
        name, _, path = item.partition("=")
        if not path:
            sys.exit(f"plot_stages.py: '{item}' is not NAME=summary.json")
        s = json.load(open(path))
        points = [(g["seconds"], 100 * g["filling_factor"]) for g in s.get("stages", [])]
        if not points:  # a run without compaction: its end only
            points = [(s["seconds"], 100 * s["filling_factor"])]
        paper = 100 * s["paper"]["computed_filling_factor"] if "paper" in s else None
        runs.append((name, points, paper))
    t_max = max(t for _, p, _ in runs for t, _ in p) * 1.05
    values = [v for _, p, _ in runs for _, v in p] + [r[2] for r in runs if r[2] is not None]
    lo, hi = min(values) - 0.5, max(values) + 0.5
    w, h, left, bottom, top, right = 720, 420, 60, 40, 20, 180
    pw, ph = w - left - right, h - top - bottom

    def x(t):
        return left + pw * t / t_max

    def y(v):
        return top + ph * (1 - (v - lo) / (hi - lo))

    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<line x1="{left}" y1="{top + ph}" x2="{left + pw}" y2="{top + ph}" stroke="black"/>',
           f'<line x1="{left}" y1="{top}" x2="{left}" y2="{top + ph}" stroke="black"/>',
           f'<text x="{left + pw / 2}" y="{h - 5}" text-anchor="middle">seconds</text>',
           f'<text x="15" y="{top + ph / 2}" transform="rotate(-90 15 {top + ph / 2})" text-anchor="middle">'
           'filling factor (%)</text>']
    step = max(1, round((hi - lo) / 6))
    v = int(lo) + 1
    while v < hi:
        svg.append(f'<line x1="{left - 4}" y1="{y(v):.1f}" x2="{left + pw}" y2="{y(v):.1f}" stroke="#ddd"/>')
        svg.append(f'<text x="{left - 6}" y="{y(v) + 4:.1f}" text-anchor="end">{v}</text>')
        v += step
    t_step = [1, 2, 5, 10, 20, 30, 60, 120, 300][[t_max / s <= 8 for s in [1, 2, 5, 10, 20, 30, 60, 120, 300]].index(True)] \
        if t_max <= 2400 else 600
    t = 0
    while t <= t_max:
        svg.append(f'<text x="{x(t):.1f}" y="{top + ph + 15}" text-anchor="middle">{t:g}</text>')
        t += t_step
    for k, (name, points, paper) in enumerate(runs):
        c = COLOURS[k % len(COLOURS)]
        path = " ".join(f"{x(t):.1f},{y(v):.1f}" for t, v in points)
        svg.append(f'<polyline points="{path}" fill="none" stroke="{c}" stroke-width="2"/>')
        for t, v in points:
            r = 5 if len(points) == 1 else 2.5
            svg.append(f'<circle cx="{x(t):.1f}" cy="{y(v):.1f}" r="{r}" fill="{c}"/>')
    for paper in sorted({r[2] for r in runs if r[2] is not None}):
        svg.append(f'<line x1="{left}" y1="{y(paper):.1f}" x2="{left + pw}" y2="{y(paper):.1f}" stroke="#555" '
                   'stroke-dasharray="5,4"/>')
    for k, (name, points, paper) in enumerate(runs):
        c = COLOURS[k % len(COLOURS)]
        ly = top + 14 + 18 * k
        svg.append(f'<line x1="{left + pw + 12}" y1="{ly - 4}" x2="{left + pw + 32}" y2="{ly - 4}" stroke="{c}" '
                   'stroke-width="2"/>')
        svg.append(f'<text x="{left + pw + 36}" y="{ly}">{name}</text>')
    svg.append(f'<text x="{left + pw + 12}" y="{top + 14 + 18 * len(runs) + 6}" fill="#555">dashed: Duriagina 2023</text>')
    svg.append("</svg>")
    open(out, "w").write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main(sys.argv)
