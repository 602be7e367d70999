#!/usr/bin/env bash
# Driver for bench_accuracy (see bench/accuracy.cpp and bench/RESULTS.md, "Accuracy at double
# (closed surfaces)"). Prints the three markdown tables.
#
#   bench/run_accuracy.sh [build dir] [max n_u torus] [max n_u variants]
set -euo pipefail
BUILD=${1:-/work/main/build-accuracy}
MAX_TORUS=${2:-1024}
MAX_VARIANTS=${3:-512}
BIN=$BUILD/bench/bench_accuracy
[[ -x $BIN ]] || { echo "missing $BIN (cmake --build $BUILD --target bench_accuracy)" >&2; exit 1; }
echo "### Torus of revolution R = 2, r = 1 (regular grid)"; echo
"$BIN" torus "$MAX_TORUS"
echo; echo "### Perturbed grids on the same torus, with and without intrinsic Delaunay flips"; echo
"$BIN" variants "$MAX_VARIANTS"
echo; echo "### Flat tori"; echo
"$BIN" flat
