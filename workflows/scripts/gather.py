#!/usr/bin/env python3
"""Gathers the summary.json of every run of a workflow into one CSV: a row per run (kind "run")
and a row per setting (kind "mean": mean, sample standard deviation and count of the density, mean
seconds), each beside the papers' figures: Duriagina 2023's computed and experimental filling
factors (from the pour's own summary) and Jiao & Torquato's maximally random jammed densities
(Phys. Rev. E 84, 041309, 2011) for the jam's solids.

    gather.py --root OUT --out table.csv OUT/pour/SETTING/fraction-F/seed-S/summary.json ... OUT/jam/SOLID/seed-S/summary.json ..."""
import argparse
import csv
import json
import os
import statistics
import sys

MRJ = {"tetrahedron": 0.763, "octahedron": 0.697, "dodecahedron": 0.716, "icosahedron": 0.707}


def run_row(root, path):
    parts = os.path.relpath(path, root).split(os.sep)
    s = json.load(open(path))
    if parts[0] == "pour":  # pour/SETTING/fraction-F/seed-S/summary.json
        paper = s.get("paper") or {}
        return {"experiment": "pour", "setting": parts[1], "case": parts[2], "seed": parts[3][5:],
                "density": s["filling_factor"], "interior": (s.get("interior") or {}).get("filling_factor", ""),
                "particles": s["particles"], "seconds": s["seconds"], "certified": s["certified"],
                "reference": paper.get("computed_filling_factor", ""),
                "reference_experimental": paper.get("experimental_filling_factor", "")}
    if parts[0] == "jam":  # jam/SOLID/seed-S/summary.json
        return {"experiment": "jam", "setting": "default", "case": parts[1], "seed": parts[2][5:],
                "density": s["density"], "interior": "", "particles": s["n"], "seconds": s["seconds"],
                "certified": (s.get("certificate") or {}).get("holds", ""),
                "reference": MRJ.get(parts[1], ""), "reference_experimental": ""}
    sys.exit(f"gather.py: {path} is neither a pour's nor a jam's summary")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("summaries", nargs="+")
    args = ap.parse_args()
    runs = [run_row(args.root, p) for p in args.summaries]
    fields = ["kind", "experiment", "setting", "case", "seed", "count", "density", "sd", "interior", "particles",
              "seconds", "certified", "reference", "reference_experimental"]
    groups = {}
    for r in runs: groups.setdefault((r["experiment"], r["setting"], r["case"]), []).append(r)
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for (experiment, setting, case), rs in sorted(groups.items()):
            d = [r["density"] for r in rs]
            w.writerow({"kind": "mean", "experiment": experiment, "setting": setting, "case": case,
                        "seed": " ".join(sorted((r["seed"] for r in rs), key=int)), "count": len(rs),
                        "density": statistics.fmean(d), "sd": statistics.stdev(d) if len(d) > 1 else "",
                        "seconds": statistics.fmean(r["seconds"] for r in rs),
                        "certified": all(r["certified"] is True for r in rs), "reference": rs[0]["reference"],
                        "reference_experimental": rs[0]["reference_experimental"]})
        for r in sorted(runs, key=lambda r: (r["experiment"], r["setting"], r["case"], int(r["seed"]))):
            w.writerow({"kind": "run", "count": 1, **r})
    print(f"gather.py: {len(runs)} runs in {len(groups)} settings -> {args.out}")


if __name__ == "__main__":
    main()
