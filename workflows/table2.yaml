# The README's tables with error bars: Duriagina 2023's three fractions in the 2000 µm box, seeds
# 1-3, the defaults, the paper's algorithm alone and with --thorough; and the jam of Jiao &
# Torquato's four solids and the cube, N = 1000, seeds 1-3 (phipack-jam's defaults). About 7 h of
# runs on 2 cores.
bin: build/examples
out: out/workflows/table2
pour:
  fractions: [1, 2, 3]
  seeds: [1, 2, 3]
  container: 2000
  settings:
    defaults: ""
    none: "--compact none"
    thorough: "--compact none --thorough"
jam:
  solids: [tetrahedron, cube, octahedron, dodecahedron, icosahedron]
  seeds: [1, 2, 3]
  n: 1000
  options: ""
