#!/usr/bin/python3
"""HOOMD-blue's HPMC timed on the scene phipack-trial-moves times: the same objects, shapes, cell
and density, trial moves a second on one CPU thread, rounds of timed sweeps, the median printed.

    phipack-trial-moves 1000 0.6 1000 3 hulls scene.json     # writes the scene, times ours
    PYTHONPATH=HOOMD_PREFIX benchmarks/hpmc_trial_moves.py scene.json [sweeps=1000] [rounds=3]

HOOMD-blue is measured here, never a dependency of phipack: build it yourself (CPU, HPMC), and
put the folder holding its `hoomd` package on PYTHONPATH. The scene goes to HOOMD through a GSD
frame (examples/tools/gsd_packing.py, Debian's python3-gsd). HPMC's move sizes are tuned to an
acceptance of 0.3 for `sweeps` sweeps first, as phipack's are; then each round runs `sweeps`
sweeps of HPMC's default four trial moves a particle, with the tuned sizes, and counts the
translation and rotation moves it tried. The last line reads as phipack-trial-moves's:
`median: 1 thread X M/s`."""
import os
import statistics
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "tools"))
import gsd.hoomd  # noqa: E402
import numpy  # noqa: E402
import gsd_packing  # noqa: E402

try:
    import hoomd
    import hoomd.hpmc
except ImportError:
    sys.exit("hpmc_trial_moves: HOOMD-blue is not importable: put its install prefix on PYTHONPATH")


def main():
    if len(sys.argv) < 2 or len(sys.argv) > 4:
        sys.exit(__doc__)
    scene = sys.argv[1]
    sweeps = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    if sweeps < 1 or rounds < 1:
        sys.exit("hpmc_trial_moves: sweeps and rounds are at least 1")
    with tempfile.TemporaryDirectory() as folder:
        frame = os.path.join(folder, "scene.gsd")
        gsd_packing.to_gsd(type("Args", (), {"input": scene, "output": frame}))
        with gsd.hoomd.open(frame, "rb") as f:
            first = f[0]
    shapes, types = first.particles.type_shapes, first.particles.types
    # HOOMD's box is centred on the origin and holds every centre: wrapped by whole lattice vectors.
    lx, ly, lz, xy, xz, yz = (float(x) for x in first.configuration.box)
    h = numpy.array([[lx, xy * ly, xz * lz], [0, ly, yz * lz], [0, 0, lz]])
    fractional = numpy.linalg.solve(h, first.particles.position.astype(numpy.float64).T).T + 0.5
    first.particles.position = (first.particles.position - numpy.floor(fractional) @ h.T).astype(numpy.float32)
    sim = hoomd.Simulation(device=hoomd.device.CPU(), seed=1)
    sim.create_state_from_snapshot(hoomd.Snapshot.from_gsd_frame(first, hoomd.communicator.Communicator()))
    mc = hoomd.hpmc.integrate.ConvexPolyhedron(default_d=0.05, default_a=0.05)
    for name, shape in zip(types, shapes):
        mc.shape[name] = {"vertices": shape["vertices"]}
    sim.operations.integrator = mc
    sim.run(0)
    if mc.overlaps != 0:
        sys.exit(f"hpmc_trial_moves: HPMC finds {mc.overlaps} overlapping pairs in {scene}")
    tune = hoomd.hpmc.tune.MoveSize.scale_solver(trigger=hoomd.trigger.Periodic(10), moves=["a", "d"], target=0.3)
    sim.operations.tuners.append(tune)
    sim.run(sweeps)
    sim.operations.tuners.remove(tune)
    print(f"HOOMD-blue {hoomd.version.version} HPMC: {sim.state.N_particles} objects of {len(types)} shapes, "
          f"tuned d {statistics.mean(mc.d[t] for t in types):.4f}, a {statistics.mean(mc.a[t] for t in types):.4f}")
    rates = []
    for r in range(rounds):
        start = time.perf_counter()
        sim.run(sweeps)
        seconds = time.perf_counter() - start
        tried = sum(mc.translate_moves) + sum(mc.rotate_moves)
        kept = mc.translate_moves[0] + mc.rotate_moves[0]
        rates.append(tried / seconds)
        print(f"round {r + 1}, 1 thread: {tried / seconds / 1e6:.3f} M trial moves/s (acceptance {kept / tried:.2f})")
    if mc.overlaps != 0:
        sys.exit(f"hpmc_trial_moves: HPMC ends with {mc.overlaps} overlapping pairs")
    print(f"median: 1 thread {statistics.median(rates) / 1e6:.3f} M/s")


if __name__ == "__main__":
    main()
