# Flat tori: the discrete harmonic forms of a flat torus are the constant forms (exact for any
# triangulation, proofs/flat-torus.md), so tau = 0.3 + 1.7i is reproduced to rounding by the energy
# and gwy methods, also on a jittered grid and through the .pmi round trip. A torus of revolution
# (R = 2, r = 1) has tau = i r / sqrt(R^2 - r^2) = i / sqrt 3; the coarse default grid is within 1e-2.
# The basis is the program's choice, so both sides are compared SL(2, Z)-reduced (0.3 + 1.7i is reduced).
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

for d in uniform alternating; do
  run gen_$d generate flat-torus --tau-re 0.3 --tau-im 1.7 --n 8 --m 8 --jitter 0.1 --diagonals $d -o "$WORK/flat_$d.pmi"
  expect_status gen_$d 0 || continue
  run per_$d period "$WORK/flat_$d.pmi" --json --quiet
  if expect_status per_$d 0; then
    "$PY" "$CLI_DIR/pmcheck.py" schema "$WORK/per_$d.out" 1 && pass "flat torus ($d): schema" || fail "flat torus ($d): schema"
    if "$PY" "$CLI_DIR/pmcheck.py" taured "$WORK/per_$d.out" 0.3 1.7 1e-12 energy gwy; then
      pass "flat torus ($d, jitter 0.1): tau = 0.3 + 1.7i to 1e-12 (energy, gwy)"
    else
      fail "flat torus ($d, jitter 0.1): tau"
    fi
  fi
done

# Decimal tau text with leading zeros (0.17, 0.08, 0.25e0, ...) is decimal, not octal: the exact
# text is the tau of the generated torus (compared SL(2, Z)-reduced to rounding).
for tau in "0 0.17" "0.08 1.25" "0.25 0.9" "-0.0625 1.0e0" "1/3 0.5"; do
  set -- $tau
  tag="lead_${1//[^0-9]/}_${2//[^0-9]/}"
  run "gen_$tag" generate flat-torus --tau-re "$1" --tau-im "$2" --n 4 --m 4 -o "$WORK/$tag.pmi"
  expect_status "gen_$tag" 0 || continue
  run "per_$tag" period "$WORK/$tag.pmi" --json --quiet
  expect_status "per_$tag" 0 || continue
  want_re="$("$PY" -c "from fractions import Fraction as F; print(float(F('$1')))")"
  want_im="$("$PY" -c "from fractions import Fraction as F; print(float(F('$2')))")"
  if out="$("$PY" "$CLI_DIR/pmcheck.py" taured "$WORK/per_$tag.out" "$want_re" "$want_im" 1e-12 energy 2>&1)"; then
    pass "generate flat-torus --tau-re $1 --tau-im $2: that tau"
  else
    fail "generate flat-torus --tau-re $1 --tau-im $2: $out"
  fi
done

# the CLI's own report agrees with the JSON
run per_text period "$WORK/flat_uniform.pmi" --method gwy
expect_status per_text 0 && grep -q "1.70000000" "$WORK/per_text.out" && grep -q "0.30000000" "$WORK/per_text.out" \
  && pass "flat torus report shows 0.30000000 + 1.70000000 i" || fail "flat torus report: $(head -c 800 "$WORK/per_text.out")"

run gen_torus generate torus -o "$WORK/torus.off"
if expect_status gen_torus 0; then
  run per_torus period "$WORK/torus.off" --json --quiet
  if expect_status per_torus 0; then
    "$PY" "$CLI_DIR/pmcheck.py" schema "$WORK/per_torus.out" 1 && pass "torus of revolution: schema" || fail "torus of revolution: schema"
    if "$PY" "$CLI_DIR/pmcheck.py" taured "$WORK/per_torus.out" 0 0.57735026918962576 1e-2 energy gwy; then
      pass "torus of revolution: reduced tau within 1e-2 of that of i/sqrt(3), i.e. i sqrt(3)"
    else
      fail "torus of revolution: tau"
    fi
  fi
fi
finish
