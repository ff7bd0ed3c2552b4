#!/usr/bin/env python3
"""The pouring example's speed-accuracy trade and its scaling, measured: runs phipack-pour with one
setting varied at a time (fraction 1, container 2000³ µm, seed 1) and containers of growing base,
and prints Markdown tables of filling factor against wall time.

    python3 benchmarks/pour_trade.py build/examples/phipack-pour [--scaling 1,4,16,100] [--quick]

Runs one after another (timings side by side in one session); the numbers go in the README."""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile


def run(exe, args, out):
    subprocess.run([exe, "--quiet", "--fresh", "--out", out] + args, check=True, stdout=subprocess.DEVNULL)
    return json.load(open(os.path.join(out, "summary.json")))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("--scaling", default="1,4,16,100")
    ap.add_argument("--quick", action="store_true", help="fewer settings")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp()
    sweeps = [
        ("trials g", "--trials", ["1", "5", "20", "60"] if a.quick else ["1", "5", "20", "60", "100"]),
        ("D tolerance", "--tolerance", ["1e-3", "1e-5", "1e-7", "1e-9"]),
        ("active layer (bounding radii)", "--layer", ["2", "4", "8"]),
        ("polyhedron points", "--irregular-points", ["8", "16", "30", "60"]),
        ("D rounds", "--rounds", ["0", "2", "8", "30"]),
        ("S", "--drop", ["fall", "lowest"]),
        ("D phi-functions", "--model", ["distance"] if a.quick else ["distance", "planes"]),
    ]
    print("| setting | value | filling factor | particles | wall time (s) | S time (s) | D time (s) | contacts/particle |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for name, flag, values in sweeps:
        for v in values:
            s = run(a.exe, ["--fraction", "1", flag, v], os.path.join(tmp, "t"))
            st = s["stats"]
            print(f"| {name} | {v} | {100 * s['filling_factor']:.2f} % | {s['particles']} | {s['seconds']:.1f} | "
                  f"{st['seconds_s']:.1f} | {st['seconds_d']:.1f} | {s['mean_contacts_per_particle']:.2f} |", flush=True)
    print()
    print("| base (µm) | height (µm) | particles poured | wall time (s) | µs per particle | filling factor |")
    print("|---|---:|---:|---:|---:|---:|")
    for k in [int(x) for x in a.scaling.split(",")]:
        side = 2000 * math.sqrt(k)
        s = run(a.exe, ["--fraction", "1", "--container", f"{side:.0f}", f"{side:.0f}", "2000"], os.path.join(tmp, "s"))
        print(f"| {side:.0f} × {side:.0f} | 2000 | {s['poured']} | {s['seconds']:.1f} | "
              f"{1e6 * s['seconds'] / s['poured']:.0f} | {100 * s['filling_factor']:.2f} % |", flush=True)


if __name__ == "__main__":
    sys.exit(main())
