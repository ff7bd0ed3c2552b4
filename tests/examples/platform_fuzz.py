#!/usr/bin/env python3
"""Random platform scenes, planned and checked: unions of randomly placed and turned members
(cylinders, oblique cylinders, prisms, hulls of random points), plain cylinders, prisms and
polyhedra, random inclinations, allowed orientations, ρ and platforms. Every run must exit 0
(every platform certified by phipack) and every platform file must pass the independent checker.

    python3 tests/examples/platform_fuzz.py EXE CHECKER OUT_DIR FIRST_SEED LAST_SEED [PLATFORMS]

PLATFORMS: how many platform files of each run to check (default all). Exits 1 on any failure."""
import json
import os
import random
import subprocess
import sys


def member(r):
    kind = r.choice(["cylinder", "prism", "polyhedron", "oblique"])
    m = {"position": [round(r.uniform(-3, 3), 2) for _ in range(3)]}
    if kind in ("cylinder", "oblique"):
        m.update({"shape": "cylinder", "diameter": round(r.uniform(1, 5), 2), "length": round(r.uniform(1, 8), 2)})
        if kind == "oblique":
            m["inclination_deg"] = r.choice([10, 20, 30])
        else:
            m["rotation_deg"] = [r.choice([0, 30, 90]), r.choice([0, 20, 90]), 0]
    elif kind == "prism":
        m.update({"shape": "prism", "sides": r.choice([3, 4, 5, 6]), "diameter": round(r.uniform(1, 5), 2),
                  "length": round(r.uniform(1, 6), 2), "rotation_deg": [r.uniform(0, 90), r.uniform(0, 90), 0]})
    else:
        m.update({"shape": "polyhedron", "points": [[round(r.uniform(-2, 2), 2) for _ in range(3)] for _ in range(8)]})
    return m


def component(r, i):
    kind = r.choice(["union", "union", "cylinder", "prism", "polyhedron"])
    c = {"name": f"P{i}", "demand": r.randint(1, 10) * 50}
    if kind == "union":
        c.update({"shape": "union", "members": [member(r) for _ in range(r.randint(2, 3))]})
    elif kind == "cylinder":
        c.update({"diameter": round(r.uniform(1.5, 6), 2), "length": round(r.uniform(3, 12), 2),
                  "inclination_deg": r.choice([0, 15, 30])})
        if r.random() < 0.3:
            c["model"] = "tilted"
    elif kind == "prism":
        c.update({"shape": "prism", "sides": r.choice([3, 4, 6]), "diameter": round(r.uniform(2, 6), 2),
                  "length": round(r.uniform(2, 10), 2)})
    else:
        c.update({"shape": "polyhedron", "points": [[round(r.uniform(-3, 3), 2) for _ in range(3)] for _ in range(10)]})
    if kind != "cylinder":
        c["inclination_deg"] = r.choice([0, 0, 10, 25])
        if r.random() < 0.4:
            c["orientations"] = [[0, 0, 0], [0, 90, 0]]
    return c


def main():
    exe, checker, out, first, last = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
    checked = int(sys.argv[6]) if len(sys.argv) > 6 else 10 ** 9
    failures = 0
    for seed in range(first, last + 1):
        r = random.Random(seed)
        scene = {"platform": {"x": r.choice([40, 60, 102]), "y": r.choice([30, 40, 64]), "height": 50},
                 "rho": r.choice([0.5, 1, 2]), "components": [component(r, i) for i in range(r.randint(1, 4))]}
        d = os.path.join(out, f"scene-{seed}")
        os.makedirs(d, exist_ok=True)
        json.dump(scene, open(os.path.join(d, "scene.json"), "w"))
        args = [exe, "--scene", os.path.join(d, "scene.json"), "--out", os.path.join(d, "out")]
        if r.random() < 0.3:
            args.append("--two-level")
        run = subprocess.run(args, capture_output=True, text=True)
        if run.returncode != 0:
            failures += 1
            print(f"seed {seed}: exit {run.returncode}: {(run.stdout.strip().splitlines() or [''])[-1]}", flush=True)
            continue
        files = sorted((f for f in os.listdir(os.path.join(d, "out")) if f.startswith("platform-") and f.endswith(".json")),
                       key=lambda f: int(f[len("platform-"):-len(".json")]))[:checked]
        for f in files:
            check = subprocess.run([sys.executable, checker, os.path.join(d, "out", f), "--rho", str(scene["rho"])],
                                   capture_output=True, text=True)
            if check.returncode != 0:
                failures += 1
                print(f"seed {seed}: {f}: {check.stdout.strip()}", flush=True)
        print(f"seed {seed}: {len(scene['components'])} types, {len(files)} platforms checked", flush=True)
    print(f"platform fuzz: seeds {first}-{last}, {failures} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
