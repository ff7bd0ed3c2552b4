# Duriagina 2023's Table 2 in small boxes (500 µm) and a small jam: a check of the workflow that
# finishes in about a minute on 2 cores (the test suite runs it). The densities of so small a box
# are far under the paper's: its walls are a large share of it.
bin: build/examples
out: out/workflows/table2-quick
pour:
  fractions: [1, 2, 3]
  seeds: [1, 2]
  container: 500
  settings:                     # a name for each setting: phipack-pour's options
    defaults: "--compact-sweeps 400"
    none: "--compact none"
jam:
  solids: [octahedron]
  seeds: [1, 2]
  n: 64
  options: "--sweeps 600"
