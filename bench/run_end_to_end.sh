#!/usr/bin/env bash
# Driver for bench_end_to_end (see bench/end_to_end.cpp and bench/RESULTS.md, "End-to-end speed
# at double").
#
#   bench/run_end_to_end.sh [build dir] [resolutions...]
#
# genus_surface(2, res) for res = 23 52 74 117 163 (10k .. 1M faces), written once as binary PLY
# to /tmp/pm_e2e_g2_r<res>.ply, then measured RUNS (default 3) times, each in a fresh process.
# Every column is the minimum over the runs (the machine is shared; the minimum is the least
# disturbed run); the ratio is min(total) / min(CHOLMOD analyse + factor + solve).
# EXTRA="--no-condition" skips the Laplacian condition estimate (a diagnostic the CLI reports).
set -euo pipefail
BUILD=${1:-/work/main/build-accuracy}
shift || true
RESOLUTIONS=${*:-23 52 74 117 163}
RUNS=${RUNS:-3}
EXTRA=${EXTRA:-}
BIN=$BUILD/bench/bench_end_to_end
[[ -x $BIN ]] || { echo "missing $BIN (cmake --build $BUILD --target bench_end_to_end)" >&2; exit 1; }

measure_min() {
  local file=$1 out="" i
  for ((i = 0; i < RUNS; i++)); do
    # shellcheck disable=SC2086
    out+="$("$BIN" measure "$file" $EXTRA)"$'\n'
  done
  printf '%s' "$out" >>"${LOG:-/dev/null}"
  printf '%s' "$out" | awk '
    { for (k = 1; k <= NF; k++) { split($k, kv, "="); key = kv[1]; val = substr($k, length(key) + 2)
        if (!(key in seen)) { seen[key] = 1; order[++n] = key; v[key] = val }
        else if (val ~ /^[0-9.]+$/ && val + 0 < v[key] + 0) v[key] = val } }
    END { for (k = 1; k <= n; k++) printf "%s=%s ", order[k], v[order[k]]; printf "\n" }'
}
field() { sed -n "s/.*\<$1=\([^ ]*\).*/\1/p" <<<"$2"; }

echo "| res | V | F | read | validate | homology | basis | geometry | factor | 2g solves | harmonic (all) | periods | **total** | CHOLMOD analyse | factor | solve | **CHOLMOD total** | ratio | peak RSS (MiB) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for r in $RESOLUTIONS; do
  f=/tmp/pm_e2e_g2_r${r}.ply
  [[ -s $f ]] || "$BIN" generate 2 "$r" "$f" >/dev/null
  m=$(measure_min "$f")
  [[ $(field status "$m") == ok ]] || { echo "unexpected: $m" >&2; exit 1; }
  tot=$(field total_s "$m"); chol=$(field chol_total_s "$m")
  printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | **%s** | %s | %s | %s | **%.3f** | %.2f | %s |\n' \
    "$r" "$(field V "$m")" "$(field F "$m")" "$(field read_s "$m")" "$(field validate_s "$m")" \
    "$(field homology_s "$m")" "$(field basis_s "$m")" "$(field geometry_s "$m")" \
    "$(field factor_s "$m")" "$(field solve_s "$m")" "$(field harmonic_s "$m")" \
    "$(field periods_s "$m")" "$tot" "$(field chol_analyse_s "$m")" "$(field chol_factor_s "$m")" \
    "$(field chol_solve_s "$m")" "$chol" "$(echo "$tot / $chol" | bc -l)" "$(field peak_mib "$m")"
done
