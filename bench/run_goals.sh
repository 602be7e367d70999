#!/usr/bin/env bash
# Issue 9's goals on one mesh, every ratio from one run (bench/RESULTS.md, "Performance (issue 9)"):
#   bench/run_goals.sh BUILD MESH [RUNS]
# per run, in fresh processes one after the other:
#   period double   `periodmatrix period MESH --json` (default options) : wall, CPU, peak
#   baseline        bench_orderings MESH 1 baseline: 12F triplets + setFromTriplets + CHOLMOD default
#   period 256      `periodmatrix period MESH --json --precision 256`
#   topology        `periodmatrix topology MESH --json`
# and prints: period/baseline and 256/double (wall and CPU).  THREADS=N adds --threads N
# (the CLI flag of issue 9); default: the library's default.
set -euo pipefail
BUILD=${1:?build dir}; MESH=${2:?mesh}; RUNS=${3:-1}
PM=$BUILD/bin/periodmatrix; BO=$BUILD/bench/bench_orderings
EXTRA=${THREADS:+--threads $THREADS}
t() { /usr/bin/time -f "%e %U %S %M" "$@" 2>&1 >/dev/null | tail -1; }
for ((i = 0; i < RUNS; i++)); do
  # shellcheck disable=SC2086
  read -r dw du ds dm <<<"$(t "$PM" period "$MESH" --json --quiet $EXTRA)"
  bl=$("$BO" "$MESH" 1 baseline | grep baseline_triplets)
  bt=$(sed 's/.*total_s=\([^ ]*\).*/\1/' <<<"$bl")
  bc_=$(sed 's/.*total_cpu=\([^ ]*\).*/\1/' <<<"$bl")
  read -r hw hu hs hm <<<"$(t "$PM" period "$MESH" --json --quiet --precision 256 $EXTRA)"
  read -r tw tu ts tm <<<"$(t "$PM" topology "$MESH" --json)"
  printf 'run %d load %s | period double wall %s s cpu %.2f s peak %d MiB | baseline %s s cpu %s s (%s) | period/baseline wall %.2f cpu %.2f | 256-bit wall %s s cpu %.2f s peak %d MiB | 256/double wall %.2f cpu %.2f | topology wall %s s peak %d MiB\n' \
    "$i" "$(cut -d' ' -f1 /proc/loadavg)" "$dw" "$(echo "$du + $ds" | bc)" $((dm / 1024)) "$bt" "$bc_" "$bl" "$(echo "$dw / $bt" | bc -l)" "$(echo "($du + $ds) / $bc_" | bc -l)" \
    "$hw" "$(echo "$hu + $hs" | bc)" $((hm / 1024)) "$(echo "$hw / $dw" | bc -l)" "$(echo "($hu + $hs) / ($du + $ds)" | bc -l)" "$tw" $((tm / 1024))
done
