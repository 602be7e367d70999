#!/bin/bash
# The seed's experiments (Section 6) on real meshes: period matrices, identification by
# Sp(2g,Z)-comparison, and the pictures. Results go to bench/RESULTS.md by hand.
#
#   tools/seed_experiments.sh BUILD_DIR OUT_DIR [IMAGES_DIR]
#
# BUILD_DIR holds bin/periodmatrix and bench/bench_export_param; OUT_DIR gets the JSON results,
# exports and PNGs; IMAGES_DIR (optional) gets copies of the README pictures.
# PM / EXPORT override the binaries; SKIP_PICTURES=1 stops after the comparisons.
set -euo pipefail
B=${1:?build dir}; OUT=${2:?output dir}; IMG=${3:-}
PM=${PM:-$B/bin/periodmatrix}; EXPORT=${EXPORT:-$B/bench/bench_export_param}
M=${PM_SHARED_DIR:-/work/shared}/meshes
TOOLS=$(cd "$(dirname "$0")" && pwd)
PY=/usr/bin/python3
mkdir -p "$OUT"
cd "$OUT"

# Feature points: extreme vertices in the normalised bounding box, matched on the second
# triangulation (nf20k is nv40k's mesh scaled by 0.1, so the radius is scaled by 0.1 too).
$PY "$TOOLS/corresponding_vertices.py" $M/kitten.nv40k.off $M/variants/kitten.nf20k.off +y -y > kitten_p1.txt
$PY "$TOOLS/corresponding_vertices.py" $M/kitten.nv40k.off $M/variants/kitten.nf20k.off -x +x > kitten_p2.txt
$PY "$TOOLS/corresponding_vertices.py" $M/kitten.nv40k.off $M/variants/kitten.nf20k.off +y -y +z > kitten_p3.txt
va() { awk -v k="$1" '$1==k {print $2}' "$2"; }
R=1.0; RB=0.1

run() { # name mesh [period options...]
  local name=$1 mesh=$2; shift 2
  /usr/bin/time -f "$name %e s" $PM period "$mesh" --json --quiet "$@" > "$name.json" 2>> times.txt
}
: > times.txt
run elephant $M/elephant.off
run kitten40k_p1 $M/kitten.nv40k.off --punch "$(va A kitten_p1.txt)" --punch-radius $R
run kitten20k_p1 $M/variants/kitten.nf20k.off --punch "$(va B kitten_p1.txt)" --punch-radius $RB
run kitten40k_p2 $M/kitten.nv40k.off --punch "$(va A kitten_p2.txt)" --punch-radius $R
run kitten20k_p2 $M/variants/kitten.nf20k.off --punch "$(va B kitten_p2.txt)" --punch-radius $RB
run kitten40k_p3 $M/kitten.nv40k.off --punch "$(va A kitten_p3.txt)" --punch-radius $R
run kitten20k_p3 $M/variants/kitten.nf20k.off --punch "$(va B kitten_p3.txt)" --punch-radius $RB
run fertility $M/fertility.off
run fertility_input $M/variants/fertility_input.off

cmp() { # a b
  $PM compare "$1.json" "$2.json" --tol "${TOL:-0.05}" --json > "cmp_$1__$2.json" || true
}
cmp kitten40k_p1 kitten20k_p1
cmp kitten40k_p2 kitten20k_p2
cmp kitten40k_p3 kitten20k_p3
cmp kitten40k_p1 kitten40k_p2
cmp kitten20k_p1 kitten40k_p2
cmp kitten40k_p1 elephant
cmp fertility fertility_input
cmp fertility kitten40k_p3
cmp fertility_input kitten20k_p3

[ "${SKIP_PICTURES:-0}" = 1 ] && exit 0

# Pictures: basis loops on the elephant (Figure 6.1), checkerboards of the holomorphic forms
# (Figures 6.3/6.4) on the elephant and on the punched kitten's sheet 0.
$PY "$TOOLS/render.py" loops $M/elephant.off --json elephant.json --out elephant_basis.png \
  --elev 15 --azim -70 --title "elephant (genus 3): a-cycles red, b-cycles blue"
$EXPORT $M/elephant.off --out export_elephant --checks 6
$PY "$TOOLS/render.py" checker export_elephant/form0.obj export_elephant/form1.obj export_elephant/form2.obj \
  --out elephant_holomorphic.png --elev 15 --azim -70 --size 3.6 --titles "phi_1|phi_2|phi_3"
$EXPORT $M/variants/kitten.nf20k.off --out export_kitten_p1 --checks 6 --punch "$(va B kitten_p1.txt)" --punch-radius $RB
$PY "$TOOLS/render.py" checker export_kitten_p1/form0.obj export_kitten_p1/form1.obj export_kitten_p1/form2.obj \
  --out kitten_punched_holomorphic.png --elev 20 --azim -60 --size 3.6 --titles "phi_1|phi_2|phi_3"
$PY "$TOOLS/render.py" loops $M/variants/kitten.nf20k.off --json kitten20k_p1.json --out kitten_punched_basis.png \
  --elev 20 --azim -60 --title "kitten, 2 holes, doubled (genus 3): sheet 0 bright, sheet 1 pale"
if [ -n "$IMG" ]; then
  mkdir -p "$IMG"
  cp elephant_basis.png elephant_holomorphic.png kitten_punched_holomorphic.png "$IMG"/
fi
