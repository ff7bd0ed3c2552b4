#!/usr/bin/env python3
"""The pouring example's speed-accuracy trade and its scaling, measured: runs phipack-pour with one
setting varied at a time (fraction 1, container 2000³ µm, seed 1, `--compact none`) and containers of growing base,
and prints Markdown tables of filling factor against wall time.

    python3 benchmarks/pour_trade.py build/examples/phipack-pour [--scaling 1,4,16,100] [--quick]

Runs one after another, so the timings are comparable; the tables go in examples/pour/README.md."""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile


def run(exe, args, out):
    # The pour alone: compaction's own trade is measured in docs/compaction.md.
    subprocess.run([exe, "--quiet", "--fresh", "--compact", "none", "--out", out] + args, check=True,
                   stdout=subprocess.DEVNULL)
    return json.load(open(os.path.join(out, "summary.json")))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("--scaling", default="1,4,16,64")
    ap.add_argument("--no-sweeps", action="store_true", help="the scaling runs only")
    ap.add_argument("--scaling-args", default="--shakes 0 --starts 1 --evaluations 100 --rounds 8",
                    help="settings of the scaling runs (cheaper than the defaults, to reach 10^5 particles in minutes)")
    ap.add_argument("--quick", action="store_true", help="fewer settings")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp()
    sweeps = [
        ("search", None, ["defaults", "--thorough"]),
        ("trials g", "--trials", ["1", "5", "20", "60", "100"]),
        ("D starts", "--starts", ["1", "2", "4"]),
        ("D tolerance", "--tolerance", ["1e-6", "1e-9", "1e-12"]),
        ("D evaluations", "--evaluations", ["60", "120", "200"]),
        ("D rounds", "--rounds", ["4", "6", "8"]),
        ("shakes", "--shakes", ["0", "1", "2", "4"]),
        ("active layer (bounding radii)", "--layer", ["2", "4", "8"]),
        ("polyhedron points", "--irregular-points", ["8", "16", "30"]),
        ("S", "--drop", ["fall", "lowest"]),
        ("finish", "--finish", ["cut", "level"]),
        ("D turn per round (rad)", "--turn", ["0.2", "0.4", "0.6", "1.0"]),
        ("D screening share", "--screen", ["0", "0.25", "1"]),
        ("irregular aspect", "--irregular-aspect", ["0.4", "0.7", "1.0"]),
        ("wall pull", "--wall-pull", ["0", "0.3", "0.6"]),
        ("D far gap (GJK skipped beyond)", "--far-gap", ["0.01", "0.05", "0.2", "inf"]),
    ]
    if a.quick: sweeps = sweeps[:2]
    if a.no_sweeps: sweeps = []
    print("| setting | value | filling factor | interior | particles | wall time (s) | S time (s) | D time (s) | contacts/particle |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for name, flag, values in sweeps:
        for v in values:
            extra = [flag, v] if flag else ([] if v == "defaults" else [v])
            s = run(a.exe, ["--fraction", "1"] + extra, os.path.join(tmp, "t"))
            st = s["stats"]
            inner = s.get("interior") or {}
            inner = f"{100 * inner['filling_factor']:.2f} %" if "filling_factor" in inner else "—"
            print(f"| {name} | {v} | {100 * s['filling_factor']:.2f} % | {inner} | {s['particles']} | {s['seconds']:.1f} | "
                  f"{st['seconds_s']:.1f} | {st['seconds_d']:.1f} | {s['mean_contacts_per_particle']:.2f} |", flush=True)
    print()
    print(f"scaling runs: fraction 1, {a.scaling_args}")
    print("| base (µm) | height (µm) | particles poured | wall time (s) | µs per particle | filling factor |")
    print("|---|---:|---:|---:|---:|---:|")
    for k in [int(x) for x in a.scaling.split(",")]:
        side = 2000 * math.sqrt(k)
        s = run(a.exe, ["--fraction", "1", "--container", f"{side:.0f}", f"{side:.0f}", "2000"] + a.scaling_args.split(),
                os.path.join(tmp, "s"))
        print(f"| {side:.0f} × {side:.0f} | 2000 | {s['poured']} | {s['seconds']:.1f} | "
              f"{1e6 * s['seconds'] / s['poured']:.0f} | {100 * s['filling_factor']:.2f} % |", flush=True)


if __name__ == "__main__":
    sys.exit(main())
