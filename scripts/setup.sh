#!/usr/bin/env bash
# Installs the Debian 12 packages phipack's build, tests, examples and benchmarks need.
# Run as root (or with sudo) on a fresh machine; safe to run again.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
pkgs=(
  build-essential cmake
  libeigen3-dev            # linear algebra (the only dependency of the core headers)
  libqhull-dev             # convex hulls of point sets (libqhull_r)
  libnlopt-cxx-dev         # NLP backend
  libfmt-dev               # formatting in examples
  catch2                   # tests (2.13)
  libbenchmark-dev         # benchmarks
  nlohmann-json3-dev libcli11-dev   # example programs: scene files, command lines
  libfcl-dev libccd-dev    # peers the benchmarks compare against
  coinor-libclp-dev        # sparse LPs: the collective compaction's steps
  coinor-libcbc-dev        # integer programs: the build-platform plans
  lib3mf-dev libzip-dev    # 3MF build files of the build platforms (lib3MF.pc links -lzip)
  python3                  # the example tests' independent packing checker, benchmark table scripts
  python3-gsd              # HOOMD-blue's GSD files both ways (examples/tools/gsd_packing.py)
  snakemake python3-matplotlib  # workflows/: runs of many seeds and settings, their tables and figures
  clang libclang-rt-14-dev # the sanitized test build and the libFuzzer targets (scripts/fuzz.sh)
)
optional=(coinor-libipopt-dev)
missing=()
for p in "${pkgs[@]}" "${optional[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${pkgs[@]}"
  $SUDO apt-get install -y -qq --no-install-recommends "${optional[@]}" || echo "setup: optional ${optional[*]} not installed; IPOPT backend disabled"
fi
