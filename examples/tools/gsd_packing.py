#!/usr/bin/python3
"""HOOMD-blue's GSD and phipack's packing file, both ways, so that a HOOMD-blue packing can be
certified (phipack-certify) and continued (phipack-jam --from), and ours opened in OVITO with their
shapes drawn. Needs Debian's python3-gsd (hence /usr/bin/python3).

    gsd_packing.py to-packing FRAME.gsd OUT.json [--frame N] [--units U]
    gsd_packing.py to-gsd PACKING.json OUT.gsd

Conventions (HOOMD-blue): configuration/box = [Lx, Ly, Lz, xy, xz, yz], the lattice vectors
a = (Lx, 0, 0), b = (xy Ly, Ly, 0), c = (xz Lz, yz Lz, Lz), positions centred on the box;
particles/orientation is a unit quaternion (w, x, y, z) taking the body frame to the box's, a
world point is position + R(q) local. particles/type_shapes holds each type's shape as JSON:
{"type": "ConvexPolyhedron", "rounding_radius": 0, "vertices": [...]} or {"type": "Sphere",
"diameter": d}; other shapes, rounded polyhedra and 2-D boxes are refused with a sentence.

to-packing: a periodic cell with the rows a, b, c; each particle an object at its position with
R(q) (q normalised in double); a convex polyhedron's faces are its hull's, found here. GSD stores
float32: the packing is the frame's numbers read exactly into doubles.

to-gsd: a periodic packing is turned, as a whole, so that its cell is HOOMD's (a along x, b in the
x-y plane; a turn moves no pair); a walled one is written in a box of its size, centred (GSD has
no walls). Cylinders have no HOOMD shape and are refused. The packing's own doubles go beside the
float32 frame as log/phipack/* chunks, and to-packing uses them only when the frame still holds
exactly what they round to: a round trip of our own file is exact, and a frame changed since
(by HOOMD-blue or by hand) is read from its own numbers."""
import argparse
import json
import math
import sys

import numpy
import gsd.hoomd


def fail(message):
    sys.exit(f"gsd_packing: {message}")


# ---- rotations
def quaternion_matrix(q):
    """R(q) for q = (w, x, y, z), normalised first (in double)."""
    w, x, y, z = (float(v) for v in q)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    if not n > 0 or not math.isfinite(n): fail(f"orientation {list(q)} is not a rotation")
    w, x, y, z = w / n, x / n, y / n, z / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def matrix_quaternion(r):
    """The unit quaternion (w ≥ 0) of a rotation matrix (Shepperd's choice of the largest term)."""
    t = r[0][0] + r[1][1] + r[2][2]
    cases = [t, r[0][0], r[1][1], r[2][2]]
    k = max(range(4), key=lambda i: cases[i])
    if k == 0:
        s = math.sqrt(1 + t) * 2
        q = [s / 4, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s]
    elif k == 1:
        s = math.sqrt(1 + r[0][0] - r[1][1] - r[2][2]) * 2
        q = [(r[2][1] - r[1][2]) / s, s / 4, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s]
    elif k == 2:
        s = math.sqrt(1 + r[1][1] - r[0][0] - r[2][2]) * 2
        q = [(r[0][2] - r[2][0]) / s, (r[0][1] + r[1][0]) / s, s / 4, (r[1][2] + r[2][1]) / s]
    else:
        s = math.sqrt(1 + r[2][2] - r[0][0] - r[1][1]) * 2
        q = [(r[1][0] - r[0][1]) / s, (r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, s / 4]
    return [-v for v in q] if q[0] < 0 else q


def matmul(a, b): return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
def apply(a, v): return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


# ---- hulls
def hull_faces(points):
    """The faces of the convex hull of a few points, each a list of vertex indices counter-clockwise
    seen from outside (every point must be a vertex of the hull, as HOOMD's are)."""
    n = len(points)
    if n < 4: fail("a convex polyhedron needs at least four vertices")
    extent = max(max(abs(c) for c in p) for p in points)
    tol = 1e-9 * extent
    sub = lambda a, b: [a[i] - b[i] for i in range(3)]
    cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    dot = lambda a, b: sum(a[i] * b[i] for i in range(3))
    planes = []
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                nrm = cross(sub(points[j], points[i]), sub(points[k], points[i]))
                length = math.sqrt(dot(nrm, nrm))
                if length <= tol * extent: continue
                nrm = [c / length for c in nrm]
                d = dot(nrm, points[i])
                side = [dot(nrm, p) - d for p in points]
                if max(side) <= tol: pass
                elif min(side) >= -tol: nrm, d, side = [-c for c in nrm], -d, [-s for s in side]
                else: continue
                on = frozenset(m for m in range(n) if abs(side[m]) <= tol)
                if not any(on == q[0] for q in planes): planes.append((on, nrm))
    faces = []
    for on, nrm in planes:
        idx = sorted(on)
        centre = [sum(points[m][c] for m in idx) / len(idx) for c in range(3)]
        u = sub(points[idx[0]], centre)
        u_len = math.sqrt(dot(u, u))
        u = [c / u_len for c in u]
        v = cross(nrm, u)
        faces.append(sorted(idx, key=lambda m: math.atan2(dot(sub(points[m], centre), v), dot(sub(points[m], centre), u))))
    used = {m for f in faces for m in f}
    if len(used) != n: fail("a ConvexPolyhedron's vertices are not all on its hull (or it is flat)")
    return faces


# ---- GSD → packing
def shape_from_gsd(text, t):
    try:
        s = json.loads(text) if isinstance(text, str) else text
    except json.JSONDecodeError:
        fail(f"type {t}: particles/type_shapes is not JSON")
    kind = s.get("type")
    if kind == "Sphere":
        return {"type": "sphere", "radius": float(s["diameter"]) / 2}
    if kind == "ConvexPolyhedron":
        if float(s.get("rounding_radius", 0)) != 0: fail(f"type {t}: a rounded ConvexPolyhedron (spheropolyhedron) is not supported")
        vertices = [[float(c) for c in v] for v in s["vertices"]]
        return {"type": "convex_polyhedron", "vertices": vertices, "faces": hull_faces(vertices)}
    fail(f"type {t}: shape {kind!r} is not supported (ConvexPolyhedron or Sphere)")


def to_packing(args):
    with gsd.hoomd.open(args.input, "rb") as trajectory:
        if len(trajectory) == 0: fail(f"{args.input} holds no frame")
        frame = trajectory[args.frame]
    lx, ly, lz, xy, xz, yz = (float(v) for v in frame.configuration.box)
    if not (lx > 0 and ly > 0 and lz > 0) or frame.configuration.dimensions != 3: fail("the box is not a 3-D box")
    n = int(frame.particles.N)
    shapes_text = frame.particles.type_shapes
    if not shapes_text or len(shapes_text) < len(frame.particles.types): fail("the frame has no particles/type_shapes")
    shapes = [shape_from_gsd(shapes_text[t], t) for t in range(len(frame.particles.types))]
    position = numpy.asarray(frame.particles.position, dtype=numpy.float64).reshape(n, 3)
    orientation = numpy.asarray(frame.particles.orientation, dtype=numpy.float64).reshape(n, 4)
    cell = [[lx, 0.0, 0.0], [xy * ly, ly, 0.0], [xz * lz, yz * lz, lz]]
    rotations = [quaternion_matrix(q) for q in orientation]
    positions = [list(map(float, p)) for p in position]
    container = {"type": "periodic", "cell": cell}
    exact = exact_chunks(frame, n)
    if exact:
        positions, rotations, container = exact
    objects = [{"shape": int(frame.particles.typeid[i]), "position": positions[i], "rotation": rotations[i]}
               for i in range(n)]
    packing = {"format": "phipack-packing", "version": 1, "units": args.units, "container": container,
               "shapes": shapes, "objects": objects}
    json.dump(packing, open(args.output, "w"))
    print(f"{args.input} frame {args.frame}: {n} particles of {len(shapes)} types -> {args.output}"
          f"{' (exact, from its phipack chunks)' if exact else ''}")


def exact_chunks(frame, n):
    """The packing's doubles from log/phipack/*, when the frame still holds what they round to."""
    log = getattr(frame, "log", {}) or {}
    if "phipack/position" not in log: return None
    pos = numpy.asarray(log["phipack/position"], dtype=numpy.float64).reshape(-1, 3)
    rot = numpy.asarray(log["phipack/rotation"], dtype=numpy.float64).reshape(-1, 3, 3)
    turn = numpy.asarray(log["phipack/turn"], dtype=numpy.float64).reshape(3, 3)
    shift = numpy.asarray(log["phipack/shift"], dtype=numpy.float64).reshape(3)
    if len(pos) != n or len(rot) != n: return None
    written_pos, written_q = frame_numbers(pos.tolist(), rot.tolist(), turn.tolist(), shift.tolist())
    if not (numpy.array_equal(written_pos, numpy.asarray(frame.particles.position, dtype=numpy.float32)) and
            numpy.array_equal(written_q, numpy.asarray(frame.particles.orientation, dtype=numpy.float32))):
        return None
    container = json.loads(bytes(numpy.asarray(log["phipack/container"], dtype=numpy.uint8)).decode())
    return pos.tolist(), rot.tolist(), container


# ---- packing → GSD
def frame_numbers(positions, rotations, turn, shift):
    """What a frame holds (float32) for the packing's objects turned by `turn` and moved by `shift`."""
    pos = numpy.array([[a + b for a, b in zip(apply(turn, p), shift)] for p in positions], dtype=numpy.float32)
    quat = numpy.array([matrix_quaternion(matmul(turn, r)) for r in rotations], dtype=numpy.float32)
    return pos.reshape(-1, 3), quat.reshape(-1, 4)


def to_gsd(args):
    p = json.load(open(args.input))
    if p.get("format") != "phipack-packing": fail(f"{args.input} is not a phipack packing file")
    container = p["container"]
    if container["type"] == "periodic":
        a, b, c = ([float(x) for x in row] for row in container["cell"])
        # The turn that puts a along x and b in the x-y plane (Gram–Schmidt), applied to everything.
        norm = lambda v: math.sqrt(sum(x * x for x in v))
        ex = [x / norm(a) for x in a]
        b_perp = [b[i] - sum(b[k] * ex[k] for k in range(3)) * ex[i] for i in range(3)]
        ey = [x / norm(b_perp) for x in b_perp]
        ez = [ex[1] * ey[2] - ex[2] * ey[1], ex[2] * ey[0] - ex[0] * ey[2], ex[0] * ey[1] - ex[1] * ey[0]]
        if sum(c[i] * ez[i] for i in range(3)) < 0: fail("the cell is left-handed")
        turn = [ex, ey, ez]
        ta, tb, tc = apply(turn, a), apply(turn, b), apply(turn, c)
        lx, ly, lz = ta[0], tb[1], tc[2]
        box = [lx, ly, lz, tb[0] / ly, tc[0] / lz, tc[1] / lz]
        shift = [0.0, 0.0, 0.0]
    else:
        size = [float(x) for x in container["size"]]
        turn = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        box = size + [0.0, 0.0, 0.0]
        shift = [-x / 2 for x in size]  # HOOMD's box is centred on the origin
    type_shapes = []
    for k, s in enumerate(p["shapes"]):
        if s["type"] == "convex_polyhedron":
            type_shapes.append({"type": "ConvexPolyhedron", "rounding_radius": 0, "vertices": s["vertices"]})
        elif s["type"] == "sphere":
            type_shapes.append({"type": "Sphere", "diameter": 2 * s["radius"]})
        else:
            fail(f"shape {k} is a {s['type']}: GSD's shapes here are ConvexPolyhedron and Sphere")
    objects = p["objects"]
    positions = [[float(x) for x in o["position"]] for o in objects]
    rotations = [[[float(x) for x in row] for row in o["rotation"]] for o in objects]
    pos, quat = frame_numbers(positions, rotations, turn, shift)
    snap = gsd.hoomd.Snapshot()
    snap.configuration.box = box
    snap.configuration.dimensions = 3
    snap.particles.N = len(objects)
    snap.particles.types = [f"shape{k}" for k in range(len(type_shapes))]
    snap.particles.typeid = [int(o["shape"]) for o in objects]
    snap.particles.position = pos
    snap.particles.orientation = quat
    snap.particles.type_shapes = type_shapes
    snap.log["phipack/position"] = numpy.array(positions, dtype=numpy.float64)
    snap.log["phipack/rotation"] = numpy.array(rotations, dtype=numpy.float64).reshape(-1, 9)
    snap.log["phipack/turn"] = numpy.array(turn, dtype=numpy.float64).reshape(9)
    snap.log["phipack/shift"] = numpy.array(shift, dtype=numpy.float64)
    snap.log["phipack/container"] = numpy.frombuffer(json.dumps(container).encode(), dtype=numpy.uint8)
    with gsd.hoomd.open(args.output, "wb") as f:
        f.append(snap)
    print(f"{args.input}: {len(objects)} objects of {len(type_shapes)} shapes -> {args.output}")


def main():
    ap = argparse.ArgumentParser(description="HOOMD-blue GSD <-> phipack packing file")
    sub = ap.add_subparsers(dest="command", required=True)
    a = sub.add_parser("to-packing")
    a.add_argument("input")
    a.add_argument("output")
    a.add_argument("--frame", type=int, default=-1, help="frame index (default: the last)")
    a.add_argument("--units", default="", help="the length unit to record")
    b = sub.add_parser("to-gsd")
    b.add_argument("input")
    b.add_argument("output")
    args = ap.parse_args()
    try:
        (to_packing if args.command == "to-packing" else to_gsd)(args)
    except (KeyError, IndexError, ValueError, TypeError) as e:
        fail(f"bad input: {e!r}")


if __name__ == "__main__":
    main()
