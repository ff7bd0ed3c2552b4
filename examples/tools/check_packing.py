#!/usr/bin/env python3
"""Re-checks a phipack packing file on its own, without phipack: every object inside the container
and no two overlapping, for every shape of the format (convex polyhedra, spheres, right and oblique
cylinders, unions of them). In a periodic cell there is no containment to check, and each object
is checked against every image of every other (and against its own images).

    python3 check_packing.py FILE [--tolerance T]

A pair of convex bodies is decided by their exact support functions (closed forms for the round
shapes; every vertex of a polyhedron):
  apart        a direction along which their extents overlap by at most the bound below: for two
               polyhedra the separating-axis test over face normals and edge-edge axes (complete:
               its least overlap is the penetration depth), otherwise the direction of the closest
               points that a GJK distance search finds, checked by the support functions;
  overlapping  for two polyhedra, every axis overlapping by more than the bound; otherwise a
               common point found inside both by more than the bound (closed-form membership);
  undecided    neither (a contact too close for the search to settle), reported with its pair.
The parts of a union, and objects that share an `owner`, are not checked against each other.

The bound is the round-off of the coordinates, not a share of the objects' size: 256 ε (ε = 2^-52)
times the largest magnitude of a placed point's coordinate, a cell vector's or the container's
side (about 5.7e-14 of the scene's extent: for a 2000 µm box, 1.1e-10 µm). --tolerance T replaces
it by T (file units).

Prints the largest penetration found (for a pair apart, zero; else the least overlap over the
directions tried, an upper bound on the depth) and the largest containment violation. Exit 0:
every pair apart and every object inside; 1: a pair overlapping or an object outside; 3: none of
those, but a pair undecided; 2: the file cannot be read (a key the format does not know is named,
with the nearest known one)."""
import argparse
import difflib
import itertools
import json
import math
import sys


def add(a, b): return (a[0] + b[0], a[1] + b[1], a[2] + b[2])
def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def scale(s, a): return (s * a[0], s * a[1], s * a[2])
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def norm(a): return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return None if n < 1e-12 else (a[0] / n, a[1] / n, a[2] / n)


def fail(message):
    print(message, file=sys.stderr)
    sys.exit(2)


class Polyhedron:
    """Placed vertices, unit face normals with their planes, edge directions."""

    def __init__(self, verts, faces):
        self.verts = verts
        self.planes, edges = [], set()
        for f in faces:
            n = unit(cross(sub(verts[f[1]], verts[f[0]]), sub(verts[f[2]], verts[f[0]])))
            if n: self.planes.append((n, max(dot(n, verts[k]) for k in f)))
            for a, b in zip(f, f[1:] + f[:1]): edges.add((min(a, b), max(a, b)))
        self.dirs = [d for d in (unit(sub(verts[b], verts[a])) for a, b in edges) if d]
        self.centre = tuple(sum(v[i] for v in verts) / len(verts) for i in range(3))
        self.radius = max(norm(sub(v, self.centre)) for v in verts)
        self.extent = max(abs(x) for v in verts for x in v)

    def support(self, n):
        return max(self.verts, key=lambda v: dot(n, v))

    def h(self, n):
        return max(dot(n, v) for v in self.verts)

    def slack(self, p):
        return min(d - dot(n, p) for n, d in self.planes)

    def moved(self, t):
        out = Polyhedron.__new__(Polyhedron)
        out.verts = [add(v, t) for v in self.verts]
        out.planes = [(n, d + dot(n, t)) for n, d in self.planes]
        out.dirs, out.radius = self.dirs, self.radius
        out.centre = add(self.centre, t)
        out.extent = max(abs(x) for v in out.verts for x in v)
        return out


class Ball:
    def __init__(self, centre, r):
        self.centre, self.r, self.radius = centre, r, r
        self.extent = max(abs(x) for x in centre) + r

    def support(self, n):
        u = unit(n)
        return self.centre if u is None else add(self.centre, scale(self.r, u))

    def h(self, n): return dot(n, self.centre) + self.r * norm(n)
    def slack(self, p): return self.r - norm(sub(p, self.centre))
    def moved(self, t): return Ball(add(self.centre, t), self.r)


class DiscPair:
    """The hull of two parallel discs of radius r, centres b and t, unit normal a: a right or an
    oblique cylinder."""

    def __init__(self, b, t, a, r):
        self.b, self.t, self.a, self.r = b, t, a, r
        self.centre = scale(0.5, add(b, t))
        self.radius = 0.5 * norm(sub(t, b)) + r
        self.height = dot(sub(t, b), a)  # > 0
        # The side's slope: a point whose horizontal distance to the axis is r − ρ is at least
        # (r − ρ)·cos(tilt) from the side.
        self.cos = self.height / norm(sub(t, b))
        self.extent = max(abs(x) for x in self.centre) + self.radius

    def disc_support(self, c, n):
        radial = sub(n, scale(dot(n, self.a), self.a))
        u = unit(radial)
        return c if u is None else add(c, scale(self.r, u))

    def support(self, n):
        p, q = self.disc_support(self.b, n), self.disc_support(self.t, n)
        return p if dot(n, p) >= dot(n, q) else q

    def h(self, n):
        radial = norm(sub(n, scale(dot(n, self.a), self.a)))
        return max(dot(n, self.b), dot(n, self.t)) + self.r * radial

    def slack(self, p):
        z = dot(sub(p, self.b), self.a)
        s = z / self.height
        axis = add(self.b, scale(s, sub(self.t, self.b)))
        off = sub(p, axis)
        rho = norm(sub(off, scale(dot(off, self.a), self.a)))
        return min(z, self.height - z, (self.r - rho) * self.cos)

    def moved(self, t): return DiscPair(add(self.b, t), add(self.t, t), self.a, self.r)


def to_world(R, t, v):
    return tuple(t[i] + sum(R[i][k] * v[k] for k in range(3)) for i in range(3))


def rotate(R, v):
    return tuple(sum(R[i][k] * v[k] for k in range(3)) for i in range(3))


def compose(outer, inner):
    (R, t), (Q, s) = outer, inner
    RQ = [[sum(R[i][m] * Q[m][j] for m in range(3)) for j in range(3)] for i in range(3)]
    return RQ, to_world(R, t, s)


KNOWN = {
    "packing": {"format", "version", "units", "container", "shapes", "objects"},
    "container": {"type", "size", "lid"},
    "periodic": {"type", "cell"},
    "object": {"shape", "position", "rotation", "size_class", "geometry", "owner"},
    "convex_polyhedron": {"type", "vertices", "faces"},
    "sphere": {"type", "radius"},
    "cylinder": {"type", "radius", "length"},
    "oblique_cylinder": {"type", "radius", "height", "shear"},
    "union": {"type", "members"},
    "member": {"shape", "position", "rotation"},
}


def require_known(obj, kind, where):
    if not isinstance(obj, dict): fail(f"{where}: not a JSON object")
    for key in obj:
        if key not in KNOWN[kind]:
            near = difflib.get_close_matches(key, sorted(KNOWN[kind]), n=1, cutoff=0)
            fail(f"{where}: unknown key '{key}' (nearest known: '{near[0] if near else ''}')")


def convex_bodies(shape, pose, where):
    """The convex bodies of a shape placed at pose = (R, t): one, or a union's members."""
    kind = shape.get("type") if isinstance(shape, dict) else None
    if kind not in KNOWN or kind in ("packing", "container", "periodic", "object", "member"):
        fail(f"{where}: unknown shape type {kind!r}")
    require_known(shape, kind, where)
    R, t = pose
    if kind == "convex_polyhedron":
        return [Polyhedron([to_world(R, t, v) for v in shape["vertices"]], shape["faces"])]
    if kind == "sphere":
        return [Ball(tuple(t), shape["radius"])]
    if kind == "cylinder":
        half = 0.5 * shape["length"]
        return [DiscPair(to_world(R, t, (0, 0, -half)), to_world(R, t, (0, 0, half)), rotate(R, (0, 0, 1)),
                         shape["radius"])]
    if kind == "oblique_cylinder":
        half, (sx, sy) = 0.5 * shape["height"], shape["shear"]
        return [DiscPair(to_world(R, t, (-sx / 2, -sy / 2, -half)), to_world(R, t, (sx / 2, sy / 2, half)),
                         rotate(R, (0, 0, 1)), shape["radius"])]
    out = []
    for m, member in enumerate(shape["members"]):
        require_known(member, "member", f"{where}.members[{m}]")
        out += convex_bodies(member["shape"], compose(pose, (member["rotation"], member["position"])),
                             f"{where}.members[{m}]")
    return out


def sat_penetration(a, b):
    """Two polyhedra: the least overlap over the face normals and edge-edge axes (0 when one
    separates); complete, so it is their penetration depth."""
    axes = [n for n, _ in a.planes] + [n for n, _ in b.planes] + \
        [c for c in (unit(cross(u, v)) for u in a.dirs for v in b.dirs) if c]
    depth = math.inf
    for n in axes:
        pa = [dot(n, v) for v in a.verts]
        pb = [dot(n, v) for v in b.verts]
        overlap = min(max(pa), max(pb)) - max(min(pa), min(pb))
        if overlap <= 0: return 0.0
        depth = min(depth, overlap)
    return depth


def closest_on_hull(points):
    """The point of the hull of ≤ 4 points nearest the origin, its weights and their subset: the
    least-norm affine projection with nonnegative weights over every subset."""
    best = None
    for size in range(1, len(points) + 1):
        for subset in itertools.combinations(range(len(points)), size):
            p0 = points[subset[0]]
            rows = [sub(points[k], p0) for k in subset[1:]]
            m = len(rows)
            # Solve G w = -E p0 for the weights of rows (Gram matrix), then λ0 = 1 − Σw.
            G = [[dot(rows[i], rows[j]) for j in range(m)] for i in range(m)]
            rhs = [-dot(rows[i], p0) for i in range(m)]
            w = solve(G, rhs)
            if w is None: continue
            lam = [1 - sum(w)] + w
            if min(lam) < 0: continue
            x = p0
            for i in range(m): x = add(x, scale(w[i], rows[i]))
            if best is None or dot(x, x) < dot(best[0], best[0]):
                best = (x, lam, subset)
    return best


def solve(G, rhs):
    m = len(G)
    if m == 0: return []
    A = [row[:] + [r] for row, r in zip(G, rhs)]
    scale_ = max(abs(x) for row in G for x in row) or 1.0
    for c in range(m):
        p = max(range(c, m), key=lambda r: abs(A[r][c]))
        if abs(A[p][c]) <= 1e-13 * scale_: return None
        A[c], A[p] = A[p], A[c]
        for r in range(m):
            if r != c:
                f = A[r][c] / A[c][c]
                A[r] = [x - f * y for x, y in zip(A[r], A[c])]
    return [A[i][m] / A[i][i] for i in range(m)]


def gjk(a, b, iterations=200):
    """GJK distance search on A − B: (v, witness) with v the nearest point of A − B found (the
    direction −v/|v| points from A to B), witness a point of both when the origin is enclosed."""
    d = sub(b.centre, a.centre)
    if norm(d) == 0: d = (1.0, 0.0, 0.0)
    pa, pb = a.support(scale(-1, d)), b.support(d)
    simplex = [(sub(pa, pb), pa, pb)]
    v = simplex[0][0]
    for _ in range(iterations):
        if dot(v, v) == 0: break
        pa, pb = a.support(scale(-1, v)), b.support(v)
        w = sub(pa, pb)
        if dot(v, v) - dot(v, w) <= 1e-15 * dot(v, v): break  # no support point nearer: converged
        if any(w == s[0] for s in simplex): break
        simplex.append((w, pa, pb))
        near = closest_on_hull([s[0] for s in simplex])
        if near is None: break
        x, lam, subset = near
        simplex = [simplex[k] for k in subset]
        if len(simplex) == 4 or dot(x, x) <= 1e-30 * max(a.extent, b.extent) ** 2:
            witness = (0.0, 0.0, 0.0)
            for weight, s in zip(lam, simplex): witness = add(witness, scale(weight, s[1]))
            return x, witness
        v = x
    return v, None


def pair_state(a, b, bound):
    """('apart' | 'overlapping' | 'undecided', least overlap over the directions tried)."""
    if isinstance(a, Polyhedron) and isinstance(b, Polyhedron):
        depth = sat_penetration(a, b)
        return ("apart" if depth <= bound else "overlapping"), depth

    def overlap(n):  # the extents of A and B along the unit n: > 0 where they overlap
        return min(a.h(n), b.h(n)) - max(-a.h(scale(-1, n)), -b.h(scale(-1, n)))

    tried = []
    if isinstance(a, Ball) and isinstance(b, Ball):
        tried.append(unit(sub(b.centre, a.centre)))
    v, witness = gjk(a, b)
    tried += [unit(v), unit(sub(b.centre, a.centre))]
    depth = min((overlap(n) for n in tried if n), default=math.inf)
    if depth <= bound: return "apart", max(depth, 0.0)
    # A common point, deep in both: from the GJK witness or the best point of the segment between
    # the centres, a compass search for the most of the least slack (a concave function).
    depth_of = lambda p: min(a.slack(p), b.slack(p))
    points = ([witness] if witness else []) + \
        [add(a.centre, scale(k / 64, sub(b.centre, a.centre))) for k in range(65)]
    p = max(points, key=depth_of)
    best, step = depth_of(p), min(a.radius, b.radius) / 4
    while best <= bound and step > bound / 4:
        trial = max((add(p, scale(step, d)) for d in COMPASS), key=depth_of)
        if depth_of(trial) > best: p, best = trial, depth_of(trial)
        else: step /= 2
    return ("overlapping" if best > bound else "undecided"), depth


COMPASS = [unit(d) for d in itertools.product((-1, 0, 1), repeat=3) if d != (0, 0, 0)]


def solve3(rows, p):
    """f with p = f[0]*rows[0] + f[1]*rows[1] + f[2]*rows[2] (Cramer's rule)."""
    a, b, c = rows
    det = dot(a, cross(b, c))
    return (dot(p, cross(b, c)) / det, dot(a, cross(p, c)) / det, dot(a, cross(b, p)) / det)


def periodic_images(objects, rows):
    """Each object's images near the cell, as (object, shift, bodies, whether it is the one in the
    cell): the object wrapped into the cell, and its copies within two bounding radii of the
    largest object of the cell's faces."""
    volume = abs(dot(rows[0], cross(rows[1], rows[2])))
    widths = [volume / norm(cross(rows[(k + 1) % 3], rows[(k + 2) % 3])) for k in range(3)]
    cut = 2 * max((o[2] for o in objects), default=0.0)
    layers = [math.ceil(cut / w) for w in widths]
    out = []
    for k, (centre, bodies, _, _) in enumerate(objects):
        f = solve3(rows, centre)
        home = [-math.floor(x) for x in f]
        for s in itertools.product(*(range(-n, n + 1) for n in layers)):
            shift = tuple(home[i] + s[i] for i in range(3))
            g = [f[i] + shift[i] for i in range(3)]
            if any(g[i] < -cut / widths[i] or g[i] > 1 + cut / widths[i] for i in range(3)): continue
            t = tuple(sum(shift[m] * rows[m][i] for m in range(3)) for i in range(3))
            out.append((k, shift, add(centre, t), [body.moved(t) for body in bodies], s == (0,) * 3))
    return out


def read_objects(p):
    """Each object as (centre, convex bodies, bounding radius, owner)."""
    shapes = p["shapes"]
    if not isinstance(shapes, list): fail("packing: shapes is not a list")
    objects = []
    for k, o in enumerate(p["objects"]):
        require_known(o, "object", f"packing: objects[{k}]")
        if not (isinstance(o["shape"], int) and 0 <= o["shape"] < len(shapes)):
            fail(f"packing: objects[{k}].shape is not the index of a shape")
        bodies = convex_bodies(shapes[o["shape"]], (o["rotation"], o["position"]), f"packing: shapes[{o['shape']}]")
        centre = bodies[0].centre if len(bodies) == 1 else tuple(o["position"])
        radius = max(norm(sub(b.centre, centre)) + b.radius for b in bodies)
        objects.append((centre, bodies, radius, o.get("owner", -1 - k)))
    return objects


def containment_violation(bodies, size, lid):
    worst = 0.0
    for b in bodies:
        for i in range(3):
            e = tuple(1.0 if j == i else 0.0 for j in range(3))
            worst = max(worst, b.h(scale(-1, e)))  # below the wall at 0
            if i < 2 or lid: worst = max(worst, b.h(e) - size[i])
    return worst


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("packing")
    ap.add_argument("--tolerance", type=float, default=None,
                    help="largest penetration or containment violation accepted, in the file's units "
                         "(default: 256 eps times the largest coordinate magnitude)")
    args = ap.parse_args()
    try:
        p = json.load(open(args.packing))
    except (OSError, ValueError) as e:
        fail(f"{args.packing}: {e}")
    if not isinstance(p, dict) or p.get("format") != "phipack-packing": fail("not a phipack packing file")
    require_known(p, "packing", "packing")
    periodic = isinstance(p["container"], dict) and p["container"].get("type") == "periodic"
    require_known(p["container"], "periodic" if periodic else "container", "packing: container")
    try:
        objects = read_objects(p)
    except (KeyError, TypeError, IndexError, ValueError) as e:
        fail(f"packing: a shape or object is malformed ({type(e).__name__}: {e})")
    extent = max((b.extent for o in objects for b in o[1]), default=0.0)
    if periodic:
        rows = p["container"]["cell"]
        extent = max([extent] + [abs(x) for row in rows for x in row])
        violation = 0.0
        items = periodic_images(objects, rows)
        home = {k: (shift, centre, bodies) for k, shift, centre, bodies, inside in items if inside}
        extent = max([extent] + [b.extent for item in items for b in item[3]])
    else:
        size, lid = p["container"]["size"], p["container"].get("lid", True)
        extent = max([extent] + [abs(x) for x in size])
        violation = max((containment_violation(o[1], size, lid) for o in objects), default=0.0)
        items = [(k, (0, 0, 0), o[0], o[1], True) for k, o in enumerate(objects)]
        home = {k: ((0, 0, 0), o[0], o[1]) for k, o in enumerate(objects)}
    bound = 256 * sys.float_info.epsilon * extent if args.tolerance is None else args.tolerance
    # A uniform grid on the bounding spheres keeps this linear in the number of objects.
    cell = 2 * max((o[2] for o in objects), default=1.0)
    grid = {}
    for item in items: grid.setdefault(tuple(int(c // cell) for c in item[2]), []).append(item)
    worst, pairs, overlapping, undecided = 0.0, 0, [], []
    for i, (si, ci, bi) in sorted(home.items()):
        key = tuple(int(c // cell) for c in ci)
        for d in itertools.product((-1, 0, 1), repeat=3):
            for j, sj, cj, bj, _ in grid.get((key[0] + d[0], key[1] + d[1], key[2] + d[2]), []):
                rel = tuple(sj[m] - si[m] for m in range(3))
                if j < i or (j == i and rel <= (0, 0, 0)): continue
                if j != i and objects[i][3] == objects[j][3]: continue  # one composed object
                if norm(sub(ci, cj)) > objects[i][2] + objects[j][2]: continue
                pairs += 1
                for a in bi:
                    for b in bj:
                        if norm(sub(a.centre, b.centre)) > a.radius + b.radius: continue
                        state, depth = pair_state(a, b, bound)
                        worst = max(worst, depth if state != "apart" else 0.0)
                        if state == "overlapping": overlapping.append((i, j, depth))
                        if state == "undecided": undecided.append((i, j, depth))
    print(f"{len(objects)} objects, {pairs} close pairs: largest penetration {worst:.3e}, "
          f"largest containment violation {max(0.0, violation):.3e} (round-off bound {bound:.2e}); "
          f"{len(overlapping)} pairs overlapping, {len(undecided)} undecided")
    for i, j, depth in overlapping[:10]:
        print(f"objects {i} and {j} overlap (by at most {depth:.3e})", file=sys.stderr)
    for i, j, depth in undecided[:10]:
        print(f"objects {i} and {j}: undecided (no direction found along which they are apart; "
              f"their extents overlap by at most {depth:.3e})", file=sys.stderr)
    if violation > bound: print(f"an object is outside the container by up to {violation:.3e}", file=sys.stderr)
    if overlapping or violation > bound: sys.exit(1)
    sys.exit(3 if undecided else 0)


if __name__ == "__main__":
    main()
