#!/usr/bin/env bash
# Validation of the pour and its Monte Carlo compaction on monodisperse Platonic solids in a box
# of 20 mean widths (docs/compaction.md): interior filling factors beside the randomly jammed
# packings of Jiao & Torquato (Phys. Rev. E 84, 041309, 2011) and the vibrated and poured ones of
# Baker & Kudrolli (Phys. Rev. E 82, 061304, 2010). Nothing here is tuned to them.
# Usage: scripts/platonic_validation.sh [OUT=out/platonic] [rounds = 2] [box = 2000 µm: 20 mean widths]
# (about half an hour at 20 mean widths; a box of 1500, 15 mean widths, takes about a third of that)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/platonic}
rounds=${2:-2}
box=${3:-2000}
build=${BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j "$(nproc)" --target phipack-pour > /dev/null
for solid in tetrahedron octahedron dodecahedron icosahedron; do
  "$build/examples/phipack-pour" --classes 100:1 --shapes "$solid:1" --container "$box" \
    --compact mc --compact-sweeps 14000 --compact-rounds "$rounds" --out "$out/$solid" --fresh --quiet > /dev/null
done
python3 - "$out" <<'PY'
import json, sys
jammed = {"tetrahedron": 0.763, "octahedron": 0.697, "dodecahedron": 0.716, "icosahedron": 0.707}
print("| solid | particles | box, poured | box, compacted | interior, compacted | Jiao & Torquato 2011, jammed | seconds |")
print("|---|---:|---:|---:|---:|---:|---:|")
for solid, ref in jammed.items():
    s = json.load(open(f"{sys.argv[1]}/{solid}/summary.json"))
    first = s["stages"][0]["filling_factor"] if s["stages"] else s["filling_factor"]
    print(f"| {solid} | {s['particles']} | {100 * first:.2f} % | {100 * s['filling_factor']:.2f} % | "
          f"**{100 * s['interior']['filling_factor']:.2f} %** | {100 * ref:.1f} % | {s['seconds']:.0f} |")
PY
