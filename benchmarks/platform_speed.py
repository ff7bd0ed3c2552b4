#!/usr/bin/env python3
"""The platform example's speed against its accuracy knobs, measured: wall time and counts as the
lattice-parameter step varies (Scheithauer 2023's scene), and wall time, platforms, the
cutting-stock LP bound and the baselines as the number of part types grows (a generated family
of cylinders and prisms on Scheithauer 2023's platform and ρ, demands 100–2000).

    python3 benchmarks/platform_speed.py build/examples/phipack-platform [--families-only]

Runs one after another; prints Markdown tables for the README."""
import random
import json
import os
import subprocess
import sys
import tempfile

GEOMETRIES = [
    {"name": "CG1", "length": 12.5, "diameter": 3, "inclination_deg": 0},
    {"name": "CG2", "length": 12.5, "diameter": 3, "inclination_deg": 15},
    {"name": "CG3", "length": 12.5, "diameter": 4.5, "inclination_deg": 15},
]


def run(exe, scene, tmp, extra=()):
    extra = list(extra)
    path = os.path.join(tmp, "scene.json")
    json.dump(scene, open(path, "w"))
    subprocess.run([exe, "--scene", path, "--out", os.path.join(tmp, "out")] + extra, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.load(open(os.path.join(tmp, "out", "summary.json")))


def family(n, seed=1):
    """n part types: cylinders (d 2–6 mm, length 6–15 mm, upright or inclined 15° / 30°) and, every
    second type, prisms (3, 4 or 6 sides, 3–7 mm across corners, 5–15 mm tall, upright or tilted
    10° / 20°); demands 100–2000 in steps of 100. The first n of one sequence, so the families nest."""
    r = random.Random(seed)
    out = []
    for i in range(n):
        if i % 2 == 1:
            c = {"name": f"P{i + 1}", "shape": "prism", "sides": r.choice([3, 4, 6]),
                 "diameter": round(r.uniform(3, 7), 2), "length": round(r.uniform(5, 15), 2),
                 "inclination_deg": r.choice([0, 0, 10, 20])}
        else:
            c = {"name": f"C{i + 1}", "diameter": round(r.uniform(2, 6), 2), "length": round(r.uniform(6, 15), 2),
                 "inclination_deg": r.choice([0, 0, 15, 30])}
        c["demand"] = r.randint(1, 20) * 100
        out.append(c)
    return out


def families(exe, tmp, base):
    print("| types | seconds | platforms | LP bound ⌈z⌉ (z) | plan − bound | baseline | one type per platform |"
          " integer program |")
    print("|---:|---:|---:|---:|---:|---|---:|---|")
    for n in [1, 2, 3, 5, 10, 20, 30]:
        s = run(exe, dict(base, components=family(n)), tmp)
        cs = s["cutting_stock"]
        kind = "stage 3 greedy" if s["greedy_kind"].startswith("stage 3") else "one type per platform"
        ip = "optimal over the columns" if cs["integer_plan_proven"] else "node limit"
        print(f"| {n} | {s['seconds']:.2f} | {s['platforms']} | {cs['lower_bound']} ({cs['lp_platforms']:.2f}) | "
              f"{s['platforms'] - cs['lower_bound']} | {s['greedy_platforms']} ({kind}) | {s['one_type_platforms']} | "
              f"{ip} |", flush=True)


def main():
    exe = sys.argv[1]
    tmp = tempfile.mkdtemp()
    base = {"platform": {"x": 102, "y": 64, "height": 100}, "rho": 1}
    if "--families-only" in sys.argv:
        families(exe, tmp, base)
        return
    print("| lattice step (mm) | seconds | single type CG1 / CG2 / CG3 | equal mix | platforms |")
    print("|---:|---:|---|---:|---:|")
    for step in [0.5, 0.2, 0.1, 0.05, 0.02, 0.01]:
        s = run(exe, dict(base, shift_step=step, components=GEOMETRIES[:3]), tmp)
        g = s["geometries"]
        print(f"| {step} | {s['seconds']:.2f} | {' / '.join(str(x['single_type_max']) for x in g)} | "
              f"{min(x['mix_count'] for x in g)} | {s['platforms']} |", flush=True)
    print()
    families(exe, tmp, base)


if __name__ == "__main__":
    main()
