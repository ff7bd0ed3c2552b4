#!/usr/bin/env python3
"""Re-checks a phipack packing.json on its own, without phipack: every convex polyhedron inside the
container and no two overlapping, by the separating-axis test (face normals and edge-edge axes).
In a periodic cell there is no containment to check, and each object is checked against every
image of every other (and against its own images).

    python3 check_packing.py DIR/packing.json [--tolerance T]

Prints the largest penetration found (the smallest overlap over all axes, an upper bound on the
depth) and the largest containment violation, in the file's units, and the bound it holds them
to; exits 1 if either exceeds it. The bound is the round-off of the coordinates, not a share of
the objects' size: 256 ε (ε = 2^-52) times the largest magnitude of a placed vertex's
coordinate, a cell vector's or the container's side (about 5.7e-14 of the scene's extent: for a
2000 µm box, 1.1e-10 µm). Placing the vertices, projecting them and forming the axes round each
result by a few ε of that magnitude, so a packing whose pairs are apart, or touch, stays under
it, and any overlap above it is an overlap of the packing as written. --tolerance T replaces the
bound by T (file units). A key the format does not know is an error naming it."""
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
    ap.add_argument("--tolerance", type=float, default=None,
                    help="largest penetration or containment violation accepted, in the file's units "
                         "(default: 256 eps times the largest coordinate magnitude)")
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
    worst, pairs, worst_pair = 0.0, 0, None
    for i, (si, a) in sorted(home.items()):
        key = tuple(int(c // cell) for c in a[3])
        for d in itertools.product((-1, 0, 1), repeat=3):
            for j, sj, b, _ in grid.get((key[0] + d[0], key[1] + d[1], key[2] + d[2]), []):
                rel = tuple(sj[m] - si[m] for m in range(3))
                if j < i or (j == i and rel <= (0, 0, 0)): continue
                if math.sqrt(dot(sub(a[3], b[3]), sub(a[3], b[3]))) > a[4] + b[4]: continue
                pairs += 1
                depth = penetration(a, b)
                if depth > worst: worst, worst_pair = depth, (i, j)
    extent = max((abs(x) for b in bodies for v in b[0] for x in v), default=0.0)
    if periodic: extent = max([extent] + [abs(x) for row in p["container"]["cell"] for x in row])
    else: extent = max([extent] + [abs(x) for x in p["container"]["size"]])
    bound = 256 * sys.float_info.epsilon * extent if args.tolerance is None else args.tolerance
    print(f"{len(bodies)} objects, {pairs} close pairs: largest penetration {worst:.3e}, "
          f"largest containment violation {max(0.0, violation):.3e} (round-off bound {bound:.2e})")
    ok = worst <= bound and violation <= bound
    if worst > bound: print(f"objects {worst_pair[0]} and {worst_pair[1]} overlap by up to {worst:.3e}", file=sys.stderr)
    if violation > bound: print(f"an object is outside the container by up to {violation:.3e}", file=sys.stderr)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
