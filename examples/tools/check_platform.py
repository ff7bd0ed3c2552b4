#!/usr/bin/env python3
"""Re-checks a build platform (a phipack packing.json of cylinders, oblique cylinders, convex
polyhedra and unions of them) on its own, without phipack: every pair at least RHO apart, every
part inside the building space and standing on the platform.

    python3 check_platform.py DIR/platform-1.json --rho 1 [--tolerance 1e-6]

A pair is proven RHO apart by a direction n whose slab separates the two parts by RHO or more:
-(h_A(n) + h_B(-n)) >= RHO, h the closed-form support functions. The direction is searched by
GJK's iteration on support points (towards the point of B − A nearest the origin), then where
that falls short by a pattern search on the sphere; a pair for which none is found fails (a
failure is not a proof of overlap, only that this check could not prove the distance). A union
is checked by its convex members, each against every member of the other parts. Exits 1 on any
failure."""
import argparse
import itertools
import json
import math
import sys


def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def mat_vec(R, v): return tuple(sum(R[i][k] * v[k] for k in range(3)) for i in range(3))
def mat_t_vec(R, v): return tuple(sum(R[k][i] * v[k] for k in range(3)) for i in range(3))


def unit(v):
    n = math.sqrt(dot(v, v))
    return (v[0] / n, v[1] / n, v[2] / n)


def mat_mat(A, B): return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


class Part:
    def __init__(self, shape, obj, owner=0):
        self.shape, self.R, self.p, self.owner = shape, obj["rotation"], tuple(obj["position"]), owner
        kind = shape["type"]
        if kind == "convex_polyhedron":
            self.world = [tuple(self.p[i] + mat_vec(self.R, v)[i] for i in range(3)) for v in shape["vertices"]]
        elif kind not in ("cylinder", "oblique_cylinder"):
            raise SystemExit("check_platform: cannot check shape type " + kind)

    def support(self, n):
        """max over the part of x·n."""
        kind = self.shape["type"]
        if kind == "convex_polyhedron":
            return max(dot(v, n) for v in self.world)
        m = mat_t_vec(self.R, n)  # n in the part's frame
        r = self.shape["radius"]
        if kind == "cylinder":
            half = self.shape["length"] / 2
            return dot(self.p, n) + half * abs(m[2]) + r * math.sqrt(max(0.0, m[0] ** 2 + m[1] ** 2))
        sx, sy = self.shape["shear"]
        top = (sx / 2, sy / 2, self.shape["height"] / 2)
        return dot(self.p, n) + abs(dot(top, m)) + r * math.sqrt(m[0] ** 2 + m[1] ** 2)

    def point(self, n):
        """A point of the part where x·n is greatest (a support point)."""
        kind = self.shape["type"]
        if kind == "convex_polyhedron":
            return max(self.world, key=lambda v: dot(v, n))
        m = mat_t_vec(self.R, n)
        r = self.shape["radius"]
        lateral = math.sqrt(m[0] ** 2 + m[1] ** 2)
        rim = (r * m[0] / lateral, r * m[1] / lateral, 0.0) if lateral > 0 else (0.0, 0.0, 0.0)
        if kind == "cylinder":
            half = self.shape["length"] / 2
            local = (rim[0], rim[1], half if m[2] >= 0 else -half)
        else:
            sx, sy = self.shape["shear"]
            top = (sx / 2, sy / 2, self.shape["height"] / 2)
            sign = 1 if dot(top, m) >= 0 else -1
            local = tuple(sign * top[i] + rim[i] for i in range(3))
        w = mat_vec(self.R, local)
        return tuple(self.p[i] + w[i] for i in range(3))

    def box(self):
        return [(-self.support(tuple(-e for e in ax)), self.support(ax)) for ax in ((1, 0, 0), (0, 1, 0), (0, 0, 1))]


def separation(a, b, n):
    """The width of the empty slab between a and b normal to n (b on the +n side)."""
    return -a.support(n) - b.support(tuple(-x for x in n))


MOVES = [m for m in itertools.product((-1, 0, 1), repeat=3) if any(m)]


def proven_gap(a, b, rho):
    """The widest slab found between a and b (b on the +n side): first GJK's iteration towards the
    point of B − A nearest the origin, from support points, keeping a simplex of at most four;
    where it falls short, a pattern search over the 26 grid moves on the sphere (the support
    functions have kinks, where coordinate moves alone stall) from the centre line and its
    horizontal part. Every direction visited gives a slab, so whatever is reached is a proof."""
    d = tuple(b.p[i] - a.p[i] for i in range(3))
    best = -math.inf
    simplex = [tuple(x - y for x, y in zip(b.point(tuple(-x for x in d)), a.point(d)))]
    v = simplex[0]
    for _ in range(200):
        vv = dot(v, v)
        if vv < 1e-30:
            break
        w = tuple(x - y for x, y in zip(b.point(tuple(-x for x in v)), a.point(v)))
        best = max(best, dot(v, w) / math.sqrt(vv))  # the slab width normal to v
        if best >= rho or vv - dot(v, w) <= 1e-14 * vv:
            break
        v, simplex = nearest_in_hull(simplex + [w])
    if best >= rho:
        return best
    for start in [d, (d[0], d[1], 0.0), (1.0, 0.0, 0.0)]:
        if dot(start, start) < 1e-24:
            continue
        n = unit(start)
        value = separation(a, b, n)
        step = 0.25
        while step > 1e-9 and value < rho:
            moved = False
            for m in MOVES:
                c = unit(tuple(n[i] + step * m[i] for i in range(3)))
                v = separation(a, b, c)
                if v > value:
                    value, n, moved = v, c, True
            if not moved:
                step /= 2
        best = max(best, value)
        if best >= rho:
            break
    return best


def solve(G, r):
    """G x = r for a small symmetric G (Gaussian elimination with pivoting); None if singular."""
    n = len(r)
    M = [list(G[i]) + [r[i]] for i in range(n)]
    for c in range(n):
        piv = max(range(c, n), key=lambda k: abs(M[k][c]))
        if abs(M[piv][c]) < 1e-300:
            return None
        M[c], M[piv] = M[piv], M[c]
        for k in range(n):
            if k != c:
                f = M[k][c] / M[c][c]
                M[k] = [M[k][j] - f * M[c][j] for j in range(n + 1)]
    return [M[i][n] / M[i][i] for i in range(n)]


def nearest_in_hull(points):
    """The point of the hull of up to four points nearest the origin, and the points it needs:
    every subset's affine nearest point, the least of those inside their subset."""
    best, keep = None, None
    for mask in range(1, 1 << len(points)):
        sub = [points[k] for k in range(len(points)) if mask >> k & 1]
        p0 = sub[0]
        e = [tuple(q[i] - p0[i] for i in range(3)) for q in sub[1:]]
        lam = solve([[dot(x, y) for y in e] for x in e], [-dot(x, p0) for x in e]) if e else []
        if lam is None or any(l < -1e-12 for l in lam) or sum(lam) > 1 + 1e-12:
            continue
        q = tuple(p0[i] + sum(l * x[i] for l, x in zip(lam, e)) for i in range(3))
        if best is None or dot(q, q) < dot(best, best):
            best, keep = q, sub
    return best, keep


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("packing")
    ap.add_argument("--rho", type=float, required=True)
    ap.add_argument("--tolerance", type=float, default=1e-6)
    args = ap.parse_args()
    data = json.load(open(args.packing))
    size = data["container"]["size"]
    parts = []  # convex pieces; a union's members share their owner
    for k, o in enumerate(data["objects"]):
        shape = data["shapes"][o["shape"]]
        if shape["type"] != "union":
            parts.append(Part(shape, o, k))
            continue
        for m in shape["members"]:
            at = {"rotation": mat_mat(o["rotation"], m["rotation"]),
                  "position": [o["position"][i] + mat_vec(o["rotation"], m["position"])[i] for i in range(3)]}
            parts.append(Part(m["shape"], at, k))
    boxes = [p.box() for p in parts]
    worst_outside, lowest_gap, pairs, failed = 0.0, math.inf, 0, 0
    bottom = {}
    for p, b in zip(parts, boxes):
        for k in range(3):
            worst_outside = max(worst_outside, -b[k][0], b[k][1] - size[k])
        bottom[p.owner] = min(bottom.get(p.owner, math.inf), b[2][0])
    for z in bottom.values():
        if abs(z) > args.tolerance:
            print("check_platform: a part does not stand on the platform (bottom at %.3g)" % z)
            failed += 1
    # Pairs whose boxes come within rho: a sweep along x.
    order = sorted(range(len(parts)), key=lambda i: boxes[i][0][0])
    for ii, i in enumerate(order):
        for j in order[ii + 1:]:
            if boxes[j][0][0] - boxes[i][0][1] >= args.rho:
                break
            if parts[i].owner == parts[j].owner:
                continue
            if any(boxes[j][k][0] - boxes[i][k][1] >= args.rho or boxes[i][k][0] - boxes[j][k][1] >= args.rho
                   for k in (1, 2)):
                continue
            pairs += 1
            gap = proven_gap(parts[i], parts[j], args.rho - args.tolerance)
            lowest_gap = min(lowest_gap, gap)
            if gap < args.rho - args.tolerance:
                failed += 1
    print("check_platform: %d parts (%d convex pieces), %d close pairs, least proven gap %.9f (searched up to rho - tolerance; rho %g), "
          "containment violation %.2e"
          % (len(bottom), len(parts), pairs, lowest_gap, args.rho, worst_outside))
    if worst_outside > args.tolerance:
        failed += 1
    if failed:
        print("check_platform: %d failures" % failed)
        sys.exit(1)


if __name__ == "__main__":
    main()
