#!/usr/bin/env python3
"""The platform example's speed against its accuracy knobs, measured: wall time and counts as the
lattice-parameter step and the number of component types vary (Scheithauer 2023's platform and ρ).

    python3 benchmarks/platform_speed.py build/examples/phipack-platform

Runs one after another; prints Markdown tables for the README."""
import json
import os
import subprocess
import sys
import tempfile

GEOMETRIES = [
    {"name": "CG1", "length": 12.5, "diameter": 3, "inclination_deg": 0},
    {"name": "CG2", "length": 12.5, "diameter": 3, "inclination_deg": 15},
    {"name": "CG3", "length": 12.5, "diameter": 4.5, "inclination_deg": 15},
    {"name": "G4", "length": 10, "diameter": 4, "inclination_deg": 0},
    {"name": "G5", "length": 8, "diameter": 2.5, "inclination_deg": 10},
]


def run(exe, scene, tmp):
    path = os.path.join(tmp, "scene.json")
    json.dump(scene, open(path, "w"))
    subprocess.run([exe, "--scene", path, "--out", os.path.join(tmp, "out")], check=True, stdout=subprocess.DEVNULL)
    return json.load(open(os.path.join(tmp, "out", "summary.json")))


def main():
    exe = sys.argv[1]
    tmp = tempfile.mkdtemp()
    base = {"platform": {"x": 102, "y": 64, "height": 100}, "rho": 1}
    print("| lattice step (mm) | seconds | single type CG1 / CG2 / CG3 | equal mix | platforms |")
    print("|---:|---:|---|---:|---:|")
    for step in [0.5, 0.2, 0.1, 0.05, 0.02, 0.01]:
        s = run(exe, dict(base, shift_step=step, components=GEOMETRIES[:3]), tmp)
        g = s["geometries"]
        print(f"| {step} | {s['seconds']:.2f} | {' / '.join(str(x['single_type_max']) for x in g)} | "
              f"{min(x['mix_count'] for x in g)} | {s['platforms']} |", flush=True)
    print()
    print("| types | seconds | equal mix (per type) | platforms for 1000 each |")
    print("|---:|---:|---:|---:|")
    for n in range(1, len(GEOMETRIES) + 1):
        s = run(exe, dict(base, components=GEOMETRIES[:n]), tmp)
        print(f"| {n} | {s['seconds']:.2f} | {min(x['mix_count'] for x in s['geometries'])} | {s['platforms']} |",
              flush=True)


if __name__ == "__main__":
    main()
