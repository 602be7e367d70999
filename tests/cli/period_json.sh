# `period MESH --json` on written meshes: the schema and its mathematics (pmcheck.py schema: V-E+F =
# chi, betti, 2g closed cycles, intersection matrix J, energy Omega symmetric with Im > 0, gwy
# symmetry defect present), for the built-in surface written as OFF/OBJ/PLY/PMI (all four give the
# same Omega: PLY and PMI bit for bit through exact numbers, OFF/OBJ through 17-digit text) and a
# genus-3 surface.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"
check_schema() {
  if "$PY" "$CLI_DIR/pmcheck.py" schema "$1" "$2"; then pass "schema of $1 (genus $2)"; else fail "schema of $1"; fi
}

for ext in off obj ply pmi; do
  run gen_$ext generate default -o "$WORK/default.$ext"
  expect_status gen_$ext 0 || continue
  run period_$ext period "$WORK/default.$ext" --json --quiet
  expect_status period_$ext 0 && check_schema "$WORK/period_$ext.out" 2
done

run builtin --json
pycheck "OFF, OBJ, PLY, PMI and the built-in surface give the same energy Omega (1e-12)" \
  "$WORK/builtin.out" "$WORK/period_off.out" "$WORK/period_obj.out" "$WORK/period_ply.out" "$WORK/period_pmi.out" <<'PY'
import json, sys
docs = [json.load(open(p))["components"][0] for p in sys.argv[1:]]
ref = docs[0]["period_matrix"]
for p, d in zip(sys.argv[2:], docs[1:]):
    for part in ("re", "im"):
        for r0, r1 in zip(ref[part], d["period_matrix"][part]):
            for a, b in zip(r0, r1):
                assert abs(float(a) - float(b)) <= 1e-12 * max(1.0, abs(float(a))), (p, part, a, b)
# same topology everywhere
for d in docs[1:]:
    for k in ("vertices", "edges", "faces", "genus", "cycles", "intersection_matrix"):
        assert d[k] == docs[0][k], k
PY

run gen3 generate genus --genus 3 --resolution 4 -o "$WORK/g3.off"
if expect_status gen3 0; then
  run period3 period "$WORK/g3.off" --json --quiet --method all
  expect_status period3 0 && check_schema "$WORK/period3.out" 3
  run report3 period "$WORK/g3.off" --method all --quiet
  expect_status report3 0 && grep -q "Omega (gwy)" "$WORK/report3.out" && pass "--method all shows gwy" \
    || fail "--method all report: $(head -c 400 "$WORK/report3.out")"
fi

run badmethod period "$WORK/default.off" --method nope
expect_status badmethod "$(code_of usage)" && pass "unknown --method is a usage error"
run badprec period "$WORK/default.off" --precision 7
expect_status badprec "$(code_of unsupported_precision)" && pass "--precision 7 is unsupported_precision"
run missing period "$WORK/does_not_exist.off"
expect_status missing "$(code_of io)" && grep -q "does_not_exist.off" "$WORK/missing.err" && pass "missing file: io, named" \
  || fail "missing file message: $(cat "$WORK/missing.err")"
finish
