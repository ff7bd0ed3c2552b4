#!/usr/bin/env python3
"""Turns phipack-bench console output (median aggregates) into the README's Markdown tables.

  ./build/benchmarks/phipack-bench --benchmark_min_warmup_time=0.5 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true > bench.txt
  python3 benchmarks/tables.py bench.txt
"""
import re
import sys

rows = {}
for line in open(sys.argv[1]):
    m = re.match(r'^(\S+)_median\s+([\d.]+) (ns|us|ms)\s+[\d.]+ \w+\s+\d+(.*)$', line.strip())
    if not m:
        continue
    name, t, unit, rest = m.groups()
    t = float(t) * {'ns': 1, 'us': 1e3, 'ms': 1e6}[unit]
    rows[name] = (t, dict(re.findall(r'(\w+)=(\S+)', rest)))


def fmt(t):
    return f"{t:.1f}" if t < 100 else f"{t:.0f}"


SI = {'a': 1e-18, 'f': 1e-15, 'p': 1e-12, 'n': 1e-9, 'u': 1e-6, 'm': 1e-3, 'k': 1e3, 'M': 1e6, 'G': 1e9}


def number(text):
    """A counter as Google Benchmark prints it (55.5112a, 0.37) as a float."""
    return float(text[:-1]) * SI[text[-1]] if text[-1] in SI else float(text)


def err(c):
    return f"{number(c['median_err']):.2g} / {number(c['max_err']):.2g}"


out = ["**Phi-functions** (ns per evaluation; `value` takes the plane as normal + offset, `angles` "
       "computes n(θ1, θ2) first, `grad` returns the value and the full gradient):", "",
       "| shape | quasi-phi value | quasi-phi angles | quasi-phi grad | containment value | containment grad | phi = signed distance |",
       "|---|---|---|---|---|---|---|"]
for s in ['cube', 'poly20', 'poly100', 'cylinder', 'oblique_cylinder']:
    keys = ['quasi_phi_value', 'quasi_phi_angles', 'quasi_phi_grad', 'containment_value', 'containment_grad',
            'phi_signed_distance']
    out.append(f"| {s.replace('_', ' ')} | " + " | ".join(fmt(rows[f'{k}/{s}'][0]) for k in keys) + " |")
out.append(f"| union (rod + 2 balls, 9 part pairs) | {fmt(rows['quasi_phi_value/union'][0])} | | "
           f"{fmt(rows['quasi_phi_grad/union'][0])} | | | |")
out.append(f"| sphere, closed form | | | | | | {fmt(rows['phi_closed_form/sphere'][0])} |")
out += ["", "**Signed distance against FCL 0.7 and libccd 2.1**, the same random pairs in the same run "
        "(µs per pair; error = |value − brute-force reference|, median / max):", "",
        "| pairs | phipack | FCL `distance` signed, GST_LIBCCD | FCL / phipack | libccd GJK+EPA | libccd MPR |",
        "|---|---|---|---|---|---|"]
for shape, sn in [(0, 'cubes'), (1, '20-vertex polyhedra')]:
    # Of the 256 random pairs, 216 cubes and 137 polyhedra overlap (counted once, seed 99).
    random_pairs = 'random pairs, most overlapping' if shape == 0 else 'random pairs, about half overlapping'
    for ov, on in [(0, random_pairs), (1, 'overlapping only')]:
        p = rows[f'peers/phipack/{shape}/{ov}']
        f = rows[f'peers/fcl_gst_libccd/{shape}/{ov}']
        cells = [f"{p[0] / 1000:.2f} ({err(p[1])})", f"{f[0] / 1000:.2f} ({err(f[1])})", f"{f[0] / p[0]:.1f}×"]
        if ov:
            g, m = rows[f'peers/libccd_gjk_epa/{shape}/1'], rows[f'peers/libccd_mpr/{shape}/1']
            cells += [f"{g[0] / 1000:.2f} ({err(g[1])})", f"{m[0] / 1000:.2f} ({err(m[1])})"]
        else:
            cells += ["—", "—"]
        out.append(f"| {sn}, {on} ({p[1]['pairs']}) | " + " | ".join(cells) + " |")
out += ["", "(libccd has no distance for separated pairs.)", "", "**Speed against accuracy** (error median / max):", "",
        "| what | float | double |", "|---|---|---|"]
for k, label in [('signed_distance_poly20', 'signed distance, 20-vertex polyhedra (vs reference)'),
                 ('signed_distance_cylinder', 'signed distance, cylinders (float vs double)')]:
    a, b = rows[f'trade/{k}/float'], rows[f'trade/{k}/double']
    out.append(f"| {label} | {a[0] / 1000:.2f} µs ({err(a[1])}) | {b[0] / 1000:.2f} µs ({err(b[1])}) |")
out.append(f"| quasi-phi value, two cubes | {fmt(rows['trade/quasi_phi_cube/float'][0])} ns | "
           f"{fmt(rows['trade/quasi_phi_cube/double'][0])} ns |")
out += ["", "| cylinder model | signed distance µs | error vs analytic cylinder (median / max) |", "|---|---|---|",
        f"| analytic cylinder | {rows['trade/signed_distance_cylinder/double'][0] / 1000:.2f} | 0 (reference) |"]
for k in [8, 16, 32, 64, 128, 256]:
    r = rows[f'trade/signed_distance_prism/{k}']
    out.append(f"| inscribed {k}-gon prism | {r[0] / 1000:.2f} | {err(r[1])} |")
print("\n".join(out))
