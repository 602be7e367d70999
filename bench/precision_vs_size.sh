#!/usr/bin/env bash
# Driver for bench_precision_vs_size (the conditioning study; see bench/precision_vs_size.cpp and
# bench/RESULTS.md, "Precision against size").
#
#   bench/precision_vs_size.sh [build dir] [phase ...]
#
# Phases (each writes bench/results/precision_vs_size.<phase>.csv and .log; run them in any order,
# a phase run again replaces its own files):
#   torus-small  tori of revolution R = 2, r = 1, n_u = 2 n_v, 1k..16k faces, every precision
#   torus-mid    100k faces: 24..512 bits (reference 512 bits)
#   torus-large  1M faces: double and 256 bits (reference 256 bits)
#   genus3       genus_surface(3, res), 2k..16k faces, successive refinements chained
#   genus2       genus_surface(2, 19), 13.9k faces: 53, 256, 512 bits (the 70-digit goal)
#   sliver       /work/shared/meshes/skull.obj (genus 2, min angle 0.10 deg), skipped if absent
#   plot         merge the phase CSVs into bench/results/precision_vs_size.csv and run gnuplot
# Default: all phases in the order above. One process per surface; single-threaded BLAS so the
# CPU seconds are comparable on the shared machine.
set -euo pipefail
BUILD=${1:-/work/main/build-conditioning}
shift || true
PHASES=("$@")
[[ ${#PHASES[@]} -gt 0 ]] || PHASES=(torus-small torus-mid torus-large genus3 genus2 sliver plot)
BIN=$BUILD/bench/bench_precision_vs_size
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=$HERE/results
MESHES=${PM_SHARED_DIR:-/work/shared}/meshes
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
mkdir -p "$OUT"
ALL=24,53,64,113,128,256,512,1024

run_phase() {
  local phase=$1 csv=$OUT/precision_vs_size.$1.csv log=$OUT/precision_vs_size.$1.log part
  if [[ $phase != plot ]]; then : >"$csv"; : >"$log"; fi
  case $phase in
    torus-small)
      for n in 16 32 64; do "$BIN" torus $n --bits $ALL --csv "$csv" | tee -a "$log"; done ;;
    torus-mid)
      "$BIN" torus 158 --bits 24,53,64,113,256,512 --csv "$csv" | tee -a "$log" ;;
    torus-large)
      "$BIN" torus 500 --bits 53,256 --csv "$csv" | tee -a "$log" ;;
    genus3)
      local prev=""
      for r in 6 9 12 17; do
        local cur=/tmp/pm_conditioning_genus3_r$r.omega
        "$BIN" genus 3 $r --bits $ALL --csv "$csv" --omega-out "$cur" ${prev:+--omega-prev "$prev"} |
          tee -a "$log"
        prev=$cur
      done ;;
    genus2)
      "$BIN" genus 2 19 --bits 53,256,512 --csv "$csv" | tee -a "$log" ;;
    sliver)
      if [[ -f $MESHES/skull.obj ]]; then
        "$BIN" mesh "$MESHES/skull.obj" --bits 24,53,64,113,256,512 --csv "$csv" | tee -a "$log"
      else
        echo "no $MESHES/skull.obj: sliver mesh skipped" | tee -a "$log"
      fi ;;
    plot)
      local merged=$OUT/precision_vs_size.csv
      echo "surface,faces,bits,rounding_error,discretisation_error,kappa_laplacian,kappa_extraction,sensitivity,seconds" >"$merged"
      for part in torus-small torus-mid torus-large genus3 genus2 sliver; do
        if [[ -s $OUT/precision_vs_size.$part.csv ]]; then
          tail -n +2 "$OUT/precision_vs_size.$part.csv" >>"$merged"
        fi
      done
      (cd "$OUT" && gnuplot "$HERE/plot_precision.gp") ;;
    *) echo "unknown phase $phase" >&2; exit 2 ;;
  esac
}

[[ -x $BIN || " ${PHASES[*]} " == " plot " ]] || {
  echo "missing $BIN (cmake --build $BUILD --target bench_precision_vs_size)" >&2; exit 1; }
for p in "${PHASES[@]}"; do
  start=$(date +%s)
  run_phase "$p"
  echo "phase $p: $(( $(date +%s) - start )) s wall" >&2
done
