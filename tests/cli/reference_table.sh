# The published reference table (reference/reference.json): `reference --check` regenerates every mesh
# with its published command and checks the digits claimed for its 256-bit discrete period matrix,
# and, for families of at most 70000 faces, that the extrapolated limit is reproduced within its
# error estimate and lies within that estimate of the exact value (tori of revolution, the doubled
# annulus, the genus-1 cover). A corrupted digit must be detected.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

TABLE="$DATA/../../reference/reference.json"
[ -f "$TABLE" ] || skip "no reference table"
run chk reference --check --file "$TABLE" --max-faces 70000
if expect_status chk 0; then
  pass "reference --check: $(tail -1 "$WORK/chk.out")"
  grep -q "^ok   torus-R2-r1: limit" "$WORK/chk.out" && pass "torus limit checked against its exact modulus" || fail "torus limit not checked"
fi
# Corrupt one claimed digit of the first entry: the check must fail.
"$PY" - "$TABLE" "$WORK/bad.json" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[1]))
e = d["entries"][0]
v = e["discrete"]["period_matrix"]["im"][0][0]
k = v.index(".") + 6
e["discrete"]["period_matrix"]["im"][0][0] = v[:k] + ("1" if v[k] != "1" else "2") + v[k + 1:]
d["entries"] = [e]
json.dump(d, open(sys.argv[2], "w"))
PYEOF
run bad reference --check --file "$WORK/bad.json"
[ "$RC" -ne 0 ] && grep -q "FAIL" "$WORK/bad.out" && pass "a corrupted digit is detected" || fail "corrupted digit not detected (status $RC)"
finish
