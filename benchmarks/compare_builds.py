#!/usr/bin/env python3
"""Times two builds of phipack-bench against each other, alternating them so that a shared
machine's drift falls on both, and prints the medians and their ratio per benchmark.

    python3 benchmarks/compare_builds.py OLD/phipack-bench NEW/phipack-bench "peers/phipack" 8
"""
import collections
import json
import statistics
import subprocess
import sys

old, new, pattern, rounds = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
times = {"old": collections.defaultdict(list), "new": collections.defaultdict(list)}
for _ in range(rounds):
    for tag, exe in (("old", old), ("new", new)):
        out = subprocess.run([exe, f"--benchmark_filter={pattern}", "--benchmark_min_time=0.3",
                              "--benchmark_format=json"], capture_output=True, text=True, check=True).stdout
        for b in json.loads(out)["benchmarks"]:
            times[tag][b["name"]].append(b["real_time"])
for name in times["old"]:
    o, n = statistics.median(times["old"][name]), statistics.median(times["new"][name])
    print(f"{name:50s} old {o:10.1f} new {n:10.1f} ns  new/old {n / o:.3f}")
