#!/usr/bin/env bash
# Driver for bench_io_topology (see bench/io_topology.cpp and bench/RESULTS.md).
#
#   bench/run_io_topology.sh [build dir] [synthetic|real|all]
#
# synthetic: genus_surface(g, res) for g = 2 (res 23 52 74 117 165) and g = 3 (res 19 42 59 94 133),
#            written once as binary PLY to /tmp/pm_bench_g<g>_r<res>.ply, then measured.
# real:      every /work/shared/meshes/**/*.{off,obj,ply} (skipped when the directory is absent).
# cli:       `periodmatrix topology MESH --json` (read + validate + homology + basis) on the 1.66M-face
#            genus-2 OFF of bench/make_big_mesh.sh, for each binary of $CLI_BINS (default: the build's),
#            alternating, RUNS times; min wall, min CPU (user + sys), max RSS and minor page faults of each,
#            and the load average before and after. BIG=path overrides. Then the stages (read, load =
#            read + validate + Δ-complex, homology, basis with dual cochains) from the bench_io_topology
#            next to each binary (<build>/bench/bench_io_topology), alternating, min over RUNS.
# Times are "CPU / wall" seconds of this process (single-threaded code: CPU is the undisturbed
# cost on a shared machine). Every measurement runs RUNS (default 3) times, each in a fresh process; the table shows the
# minimum of each column over the runs (the machine is shared, the minimum is the least disturbed).
set -euo pipefail
BUILD=${1:-/work/main/build-bench}
WHAT=${2:-all}
RUNS=${RUNS:-3}
BIN=$BUILD/bench/bench_io_topology
MESHES=${PM_SHARED_DIR:-/work/shared}/meshes
[[ -x $BIN ]] || { echo "missing $BIN (cmake --build $BUILD --target bench_io_topology)" >&2; exit 1; }

# min over runs of every numeric key=value field; non-numeric fields from the first run.
measure_min() {
  local file=$1 out="" i
  for ((i = 0; i < RUNS; i++)); do out+="$("$BIN" measure "$file")"$'\n'; done
  printf '%s' "$out" | awk '
    { for (k = 1; k <= NF; k++) { split($k, kv, "="); key = kv[1]; val = substr($k, length(key) + 2)
        if (!(key in seen)) { seen[key] = 1; order[++n] = key; v[key] = val }
        else if (val ~ /^[0-9.]+$/ && val + 0 < v[key] + 0) v[key] = val } }
    END { for (k = 1; k <= n; k++) printf "%s=%s ", order[k], v[order[k]]; printf "\n" }'
}
field() { sed -n "s/.*\<$1=\([^ ]*\).*/\1/p" <<<"$2"; }

# "cpu / wall" of one stage, seconds
cw() { printf '%s / %s' "$(field "$1"_cpu "$2")" "$(field "$1"_s "$2")"; }

if [[ $WHAT == synthetic || $WHAT == all ]]; then
  echo "| g | res | V | F | PLY MiB | read | load | homology | basis | homology + lengths + basis | peak RSS MiB |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
  for spec in 2:23 2:52 2:74 2:117 2:165 3:19 3:42 3:59 3:94 3:133; do
    g=${spec%%:*}; r=${spec##*:}
    f=/tmp/pm_bench_g${g}_r${r}.ply
    [[ -s $f ]] || "$BIN" generate "$g" "$r" "$f" >/dev/null
    m=$(measure_min "$f")
    [[ $(field status "$m") == ok ]] || { echo "unexpected: $m" >&2; exit 1; }
    topo_cpu=$(echo "$(field homology_cpu "$m") + $(field lengths_cpu "$m") + $(field basis_cpu "$m")" | bc -l)
    topo_wall=$(echo "$(field homology_s "$m") + $(field lengths_s "$m") + $(field basis_s "$m")" | bc -l)
    printf '| %s | %s | %s | %s | %.1f | %s | %s | %s | %s | %.3f / %.3f | %s |\n' "$g" "$r" \
      "$(field V "$m")" "$(field F "$m")" "$(echo "$(stat -c %s "$f") / 1048576" | bc -l)" \
      "$(cw read "$m")" "$(cw load "$m")" "$(cw homology "$m")" "$(cw basis "$m")" \
      "$topo_cpu" "$topo_wall" "$(field peak_mib "$m")"
  done
fi

if [[ $WHAT == cli ]]; then
  BIG=${BIG:-/work/big/pretzel_1.66M.off}
  [[ -s $BIG ]] || bench/make_big_mesh.sh "$BUILD/bin/periodmatrix" "$BIG"
  read -r -a bins <<<"${CLI_BINS:-$BUILD/bin/periodmatrix}"
  declare -A wall cpu rss faults
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
  for ((i = 0; i < RUNS; i++)); do
    for b in "${bins[@]}"; do
      out=$( { /usr/bin/time -f "%e %U %S %M %R" "$b" topology "$BIG" --json >/dev/null; } 2>&1 | tail -1)
      read -r w u s m r <<<"$out"
      c=$(echo "$u + $s" | bc -l)
      [[ -z ${wall[$b]:-} ]] || (( $(echo "$w < ${wall[$b]}" | bc -l) )) && wall[$b]=$w
      [[ -z ${cpu[$b]:-} ]] || (( $(echo "$c < ${cpu[$b]}" | bc -l) )) && cpu[$b]=$c
      [[ -z ${rss[$b]:-} ]] || (( m > ${rss[$b]} )) && rss[$b]=$m
      faults[$b]=$r
    done
  done
  echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo
  echo "| binary | min wall s | min CPU s (user + sys) | peak RSS MiB | minor page faults |"
  echo "|---|---|---|---|---|"
  for b in "${bins[@]}"; do
    printf '| %s | %s | %s | %.0f | %s |\n' "$b" "${wall[$b]}" "${cpu[$b]}" "$(echo "${rss[$b]} / 1024" | bc -l)" "${faults[$b]}"
  done
  # stages, from the bench driver of each binary's build (skipped when it is not built)
  declare -A stage
  for ((i = 0; i < RUNS; i++)); do
    for b in "${bins[@]}"; do
      drv=$(dirname "$b")/../bench/bench_io_topology
      [[ -x $drv ]] && stage[$b]+="$("$drv" measure "$BIG")"$'\n'
    done
  done
  echo
  echo "| binary | read | load (read + validate + complex) | homology | basis (with dual cochains) | peak RSS MiB |"
  echo "|---|---|---|---|---|---|"
  for b in "${bins[@]}"; do
    [[ -n ${stage[$b]:-} ]] || continue
    m=$(printf '%s' "${stage[$b]}" | awk '
      { for (k = 1; k <= NF; k++) { split($k, kv, "="); key = kv[1]; val = substr($k, length(key) + 2)
          if (!(key in v) || (val ~ /^[0-9.]+$/ && val + 0 < v[key] + 0)) v[key] = val; if (!(key in o)) o[key] = ++n } }
      END { for (key in v) printf "%s=%s ", key, v[key]; printf "\n" }')
    printf '| %s | %s | %s | %s | %s | %s |\n' "$b" "$(cw read "$m")" "$(cw load "$m")" "$(cw homology "$m")" \
      "$(cw basis "$m")" "$(field peak_mib "$m")"
  done
  echo "(stage cells: min CPU s / min wall s over the runs)"
  exit 0
fi

if [[ ($WHAT == real || $WHAT == all) ]]; then
  if [[ ! -d $MESHES ]]; then echo "no $MESHES: real meshes skipped"; exit 0; fi
  echo
  echo "| mesh | V | F | components | genus | load | homology | basis | peak RSS MiB |"
  echo "|---|---|---|---|---|---|---|---|---|"
  find "$MESHES" -type f \( -iname '*.off' -o -iname '*.obj' -o -iname '*.ply' \) | sort | while read -r f; do
    m=$(measure_min "$f")
    name=${f#"$MESHES"/}
    if [[ $(field status "$m") == rejected ]]; then
      printf '| %s | – | – | – | rejected: %s %s | %s | – | – | %s |\n' "$name" "$(field code "$m")" \
        "$(field element "$m" | tr _ ' ')" "$(cw load "$m")" "$(field peak_mib "$m")"
    else
      printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$name" "$(field V "$m")" "$(field F "$m")" \
        "$(field components "$m")" "$(field genus "$m")" "$(cw load "$m")" \
        "$(cw homology "$m")" "$(cw basis "$m")" "$(field peak_mib "$m")"
    fi
  done
fi
