#!/usr/bin/env python3
"""Re-checks a phipack packing.json on its own, without phipack: every convex polyhedron inside the
container and no two overlapping, by the separating-axis test (face normals and edge-edge axes).
In a periodic cell there is no containment to check, and each object is checked against every
image of every other (and against its own images).

    python3 check_packing.py DIR/packing.json [--tolerance 1e-6]

Prints the largest penetration found (the smallest overlap over all axes, an upper bound on the
depth) and the largest containment violation, in the file's units; exits 1 if either exceeds the
tolerance times the mean object size. A key the format does not know is an error naming it."""
import argparse
import difflib
import itertools
import json
import math
import sys


def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(a):
    n = math.sqrt(dot(a, a))
    return None if n < 1e-12 else (a[0] / n, a[1] / n, a[2] / n)


def placed(shape, obj):
    R, t = obj["rotation"], obj["position"]
    verts = [tuple(t[i] + sum(R[i][k] * v[k] for k in range(3)) for i in range(3)) for v in shape["vertices"]]
    normals, edges = [], set()
    for f in shape["faces"]:
        n = unit(cross(sub(verts[f[1]], verts[f[0]]), sub(verts[f[2]], verts[f[0]])))
        if n: normals.append(n)
        for a, b in zip(f, f[1:] + f[:1]): edges.add((min(a, b), max(a, b)))
    dirs = [d for d in (unit(sub(verts[b], verts[a])) for a, b in edges) if d]
    centre = tuple(sum(v[i] for v in verts) / len(verts) for i in range(3))
    radius = max(math.sqrt(dot(sub(v, centre), sub(v, centre))) for v in verts)
    return verts, normals, dirs, centre, radius


def penetration(a, b):
    axes = a[1] + b[1] + [c for c in (unit(cross(u, v)) for u in a[2] for v in b[2]) if c]
    depth = math.inf
    for n in axes:
        pa = [dot(n, v) for v in a[0]]
        pb = [dot(n, v) for v in b[0]]
        overlap = min(max(pa), max(pb)) - max(min(pa), min(pb))
        if overlap <= 0: return 0.0
        depth = min(depth, overlap)
    return depth


KNOWN = {
    "packing": {"format", "version", "units", "container", "shapes", "objects"},
    "container": {"type", "size"},
    "periodic": {"type", "cell"},
    "object": {"shape", "position", "rotation", "size_class", "geometry"},
    "convex_polyhedron": {"type", "vertices", "faces"},
}


def translated(body, t):
    verts, normals, dirs, centre, radius = body
    return [tuple(v[i] + t[i] for i in range(3)) for v in verts], normals, dirs, \
        tuple(centre[i] + t[i] for i in range(3)), radius


def solve3(rows, p):
    """f with p = f[0]*rows[0] + f[1]*rows[1] + f[2]*rows[2] (Cramer's rule)."""
    a, b, c = rows
    det = dot(a, cross(b, c))
    return (dot(p, cross(b, c)) / det, dot(a, cross(p, c)) / det, dot(a, cross(b, p)) / det)


def periodic_images(bodies, rows):
    """Each object's images near the cell, as (object, shift, body, whether it is the one in the
    cell): the object wrapped into the cell, and its copies within two bounding radii of the largest object of the cell's faces."""
    volume = abs(dot(rows[0], cross(rows[1], rows[2])))
    widths = [volume / math.sqrt(dot(cross(rows[(k + 1) % 3], rows[(k + 2) % 3]),
                                     cross(rows[(k + 1) % 3], rows[(k + 2) % 3]))) for k in range(3)]
    cut = 2 * max((b[4] for b in bodies), default=0.0)
    layers = [math.ceil(cut / w) for w in widths]
    out = []
    for k, b in enumerate(bodies):
        f = solve3(rows, b[3])
        home = [-math.floor(x) for x in f]
        for s in itertools.product(*(range(-n, n + 1) for n in layers)):
            shift = tuple(home[i] + s[i] for i in range(3))
            g = [f[i] + shift[i] for i in range(3)]
            if any(g[i] < -cut / widths[i] or g[i] > 1 + cut / widths[i] for i in range(3)): continue
            t = tuple(sum(shift[m] * rows[m][i] for m in range(3)) for i in range(3))
            out.append((k, shift, translated(b, t), s == (0,) * 3))
    return out


def require_known(obj, kind, where):
    """A key the format does not know is an error naming it and the nearest known key."""
    if not isinstance(obj, dict): sys.exit(f"{where}: not a JSON object")
    for key in obj:
        if key not in KNOWN[kind]:
            near = difflib.get_close_matches(key, sorted(KNOWN[kind]), n=1, cutoff=0)
            sys.exit(f"{where}: unknown key '{key}' (nearest known: '{near[0] if near else ''}')")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("packing")
    ap.add_argument("--tolerance", type=float, default=1e-6)
    args = ap.parse_args()
    p = json.load(open(args.packing))
    if not isinstance(p, dict) or p.get("format") != "phipack-packing": sys.exit("not a phipack packing file")
    require_known(p, "packing", "packing")
    periodic = isinstance(p["container"], dict) and p["container"].get("type") == "periodic"
    require_known(p["container"], "periodic" if periodic else "container", "packing: container")
    bodies = []
    for k, o in enumerate(p["objects"]):
        require_known(o, "object", f"packing: object {k}")
        s = p["shapes"][o["shape"]]
        if s["type"] != "convex_polyhedron": sys.exit("this checker handles convex polyhedra only, not " + s["type"])
        require_known(s, "convex_polyhedron", f"packing: shape {o['shape']}")
        bodies.append(placed(s, o))
    if periodic:
        # Every image near the cell; a pair is (an object in the cell, an image of another, or of
        # itself), each counted once: the first has the lower index, or for an object and its own
        # image, the image's shift from it is lexicographically positive.
        violation = 0.0
        items = periodic_images(bodies, p["container"]["cell"])
        home = {k: (shift, body) for k, shift, body, inside in items if inside}
    else:
        size = p["container"]["size"]
        violation = max((max(-v[i], v[i] - size[i]) for b in bodies for v in b[0] for i in range(3)), default=0.0)
        items = [(k, (0, 0, 0), b, True) for k, b in enumerate(bodies)]
        home = {k: ((0, 0, 0), b) for k, b in enumerate(bodies)}
    # A uniform grid on the bounding spheres keeps this linear in the number of objects.
    cell = 2 * max((b[4] for b in bodies), default=1.0)
    grid = {}
    for item in items: grid.setdefault(tuple(int(c // cell) for c in item[2][3]), []).append(item)
    worst, pairs = 0.0, 0
    for i, (si, a) in sorted(home.items()):
        key = tuple(int(c // cell) for c in a[3])
        for d in itertools.product((-1, 0, 1), repeat=3):
            for j, sj, b, _ in grid.get((key[0] + d[0], key[1] + d[1], key[2] + d[2]), []):
                rel = tuple(sj[m] - si[m] for m in range(3))
                if j < i or (j == i and rel <= (0, 0, 0)): continue
                if math.sqrt(dot(sub(a[3], b[3]), sub(a[3], b[3]))) > a[4] + b[4]: continue
                pairs += 1
                worst = max(worst, penetration(a, b))
    mean_size = sum(2 * b[4] for b in bodies) / max(1, len(bodies))
    print(f"{len(bodies)} objects, {pairs} close pairs: largest penetration {worst:.3e}, "
          f"largest containment violation {max(0.0, violation):.3e}")
    ok = worst <= args.tolerance * mean_size and violation <= args.tolerance * mean_size
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
