# periodmatrix study (proofs/precision.md §7): on a 256-face torus of revolution with 2 levels of
# midpoint subdivision, the CSV has one row per level and precision with the documented columns;
# the faces quadruple per level; the rounding error falls with the precision at every level (113
# bits at least 1e15 times below 24 bits) and sits near 2^-p (between 2^-p/100 and 2^-p·κ); the
# discretisation error falls with the level; the PNG is a PNG; the final sentence says double
# stays enough, with the CSV's figures. On a jittered flat torus (cotan Ω exact for a flat metric,
# proofs/flat-torus.md; the subdivided levels only carry its lengths rounded to double) the discretisation error
# is below double's rounding, and the sentence says double stops being enough at level 0. Bad
# input: the usual error codes.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run gen generate torus --R 2 --r 1 --n 16 --m 8 -o "$WORK/torus.off"
expect_status gen 0 || fail "generate torus"
run st study "$WORK/torus.off" --precisions 113,24,53 --levels 2 --out "$WORK/out"
if expect_status st 0; then
  if "$PY" - "$WORK/out/study.csv" "$WORK/st.out" <<'PYEOF'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
cols = ["level", "faces", "precision", "bits", "effective_bits", "reference_bits", "rounding_error",
        "step_to_next_level", "distance_to_limit", "discretisation_error", "kappa_laplacian", "seconds",
        "reference_seconds", "status"]
assert list(rows[0].keys()) == cols, list(rows[0].keys())
assert len(rows) == 9, len(rows)
assert [r["precision"] for r in rows] == ["24"] * 3 + ["53"] * 3 + ["113"] * 3   # sorted by bits
at = {(int(r["level"]), int(r["bits"])): r for r in rows}
for k in range(3):
    assert int(at[k, 24]["faces"]) == 256 * 4 ** k
    e = {b: float(at[k, b]["rounding_error"]) for b in (24, 53, 113)}
    assert all(at[k, b]["status"] == "ok" for b in (24, 53, 113))
    assert e[24] > e[53] > e[113] > 0, e
    assert e[113] < 1e-15 * e[24], e
    kappa = float(at[k, 53]["kappa_laplacian"])
    for b in (24, 53, 113):
        assert int(at[k, b]["effective_bits"]) >= b and int(at[k, b]["reference_bits"]) >= 2 * b
        assert 2.0 ** -b / 100 < e[b] < 2.0 ** -b * kappa, (b, e[b], kappa)
d = [float(at[k, 53]["discretisation_error"]) for k in range(3)]
assert d[0] > d[1] > d[2] > 0, d
assert math.isnan(float(at[2, 53]["step_to_next_level"])) and float(at[0, 53]["step_to_next_level"]) > 0
last = open(sys.argv[2]).read().strip().splitlines()[-1]
want = ("Double (53 bits) stays enough for this mesh up to the largest size tried, 4096 faces (level 2): "
        "its rounding error %.2e" % float(at[2, 53]["rounding_error"]))
assert last.startswith(want), (last, want)
assert ("the discretisation error %.2e" % d[2]) in last, last
# The trend clause: where the two would meet lies beyond the largest size (the gap is still open).
import re
m = re.search(r"would meet near ([0-9.e+]+) faces\.$", last)
assert m and float(m.group(1)) > 4096, last
PYEOF
  then pass "study: CSV rows and columns, errors fall with precision and level, final sentence"
  else fail "study: CSV or final sentence"; fi
  head -c 8 "$WORK/out/study.png" | od -An -tx1 | tr -d ' \n' | grep -qx '89504e470d0a1a0a' \
    && pass "study: study.png is a PNG" || fail "study: study.png is not a PNG"
  [ "$(grep -c '^periodmatrix: study: level' "$WORK/st.err")" -eq 9 ] && pass "study: one progress line per run" \
    || fail "study: progress lines"
fi
run stq study "$WORK/torus.off" --precisions 24,53 --levels 1 --out "$WORK/outq" --quiet
expect_status stq 0 && [ ! -s "$WORK/stq.err" ] && pass "study --quiet: nothing on stderr" || fail "study --quiet"

run flat generate flat-torus --tau-re 0.3 --tau-im 1.1 --n 3 --m 3 --jitter 0.1 -o "$WORK/flat.pmi"
run stf study "$WORK/flat.pmi" --precisions 53,113 --levels 2 --out "$WORK/flat" --quiet
if expect_status stf 0 && tail -1 "$WORK/stf.out" | grep -q '^Double (53 bits) stops being enough for this mesh at level 0 (18 faces): its rounding error'; then
  pass "study: nearly flat torus, double stops being enough at once"
else fail "study: nearly flat torus"; fi

run bad1 study "$WORK/torus.off" --precisions 24,abc --out "$WORK/b"
expect_status bad1 "$(code_of unsupported_precision)" && pass "study: bad precision" || fail "study: bad precision"
run bad2 study "$WORK/torus.off" --precisions 24,,53 --out "$WORK/b"
expect_status bad2 "$(code_of usage)" && pass "study: empty precision entry" || fail "study: empty precision entry"
run bad3 study "$WORK/torus.off" --precisions 53
expect_status bad3 "$(code_of usage)" && pass "study: missing --out" || fail "study: missing --out"
touch "$WORK/plainfile"
run bad4 study "$WORK/torus.off" --precisions 53 --out "$WORK/plainfile/sub"
expect_status bad4 "$(code_of io)" && pass "study: unwritable DIR" || fail "study: unwritable DIR"
run bad5 study "$WORK/torus.off" --levels 0 --out "$WORK/b"
expect_status bad5 "$(code_of usage)" && pass "study: --levels 0" || fail "study: --levels 0"
run bad6 study "$DATA/cli/octahedron.off" --precisions 53 --out "$WORK/b"
expect_status bad6 "$(code_of usage)" && grep -q 'non-empty period matrix' "$WORK/bad6.err" \
  && pass "study: genus 0 refused" || fail "study: genus 0"
finish
