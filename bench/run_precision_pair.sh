#!/usr/bin/env bash
# Issue 9 goal 3: `period` at double and at 256 bits on one mesh, back to back in fresh processes, RUNS
# times (bench/RESULTS.md, "256 bits against double (helper mp256)"):
#   bench/run_precision_pair.sh BUILD MESH [RUNS] [BITS]
# prints per run: the load average, wall / CPU (user + sys) / peak RSS of each side and the ratios
# 256/double of wall and CPU. EXTRA="--threads 1" (say) is passed to both sides.
set -euo pipefail
BUILD=${1:?build dir}; MESH=${2:?mesh}; RUNS=${3:-1}; BITS=${4:-256}
PM=$BUILD/bin/periodmatrix
t() { /usr/bin/time -f "%e %U %S %M" "$@" 2>&1 >/dev/null | tail -1; }
for ((i = 0; i < RUNS; i++)); do
  load=$(cut -d' ' -f1 /proc/loadavg)
  # shellcheck disable=SC2086
  read -r dw du ds dm <<<"$(t "$PM" period "$MESH" --json --quiet ${EXTRA:-})"
  # shellcheck disable=SC2086
  read -r hw hu hs hm <<<"$(t "$PM" period "$MESH" --json --quiet --precision "$BITS" ${EXTRA:-})"
  printf 'run %d load %s | double wall %s s cpu %.2f s peak %d MiB | %s bits wall %s s cpu %.2f s peak %d MiB | ratio wall %.2f cpu %.2f\n' \
    "$i" "$load" "$dw" "$(echo "$du + $ds" | bc)" $((dm / 1024)) "$BITS" "$hw" "$(echo "$hu + $hs" | bc)" $((hm / 1024)) \
    "$(echo "$hw / $dw" | bc -l)" "$(echo "($hu + $hs) / ($du + $ds)" | bc -l)"
done
