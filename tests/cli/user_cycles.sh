# --cycles FILE. (1) The cycles of a previous run, fed back, give bit for bit the same Omega (same
# walks, same cochains, same solves). (2) a_1 -> a_1 + b_1 (a symplectic change of basis M) gives
# M.Omega = Omega (I + E_11 Omega)^-1, computed independently here. (3) A basis with a_1 and b_1
# exchanged is not canonical (intersection matrix != J) but is a basis of H_1: `topology` reports
# its intersection matrix and `period` refuses it with bad_cycles, naming that matrix. (4) Walks that are not closed / not a basis are bad_cycles.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run gen generate default -o "$WORK/g2.off"
expect_status gen 0 || finish
run first period "$WORK/g2.off" --json --quiet
expect_status first 0 || finish
"$PY" "$CLI_DIR/pmcheck.py" cycles "$WORK/first.out" "$WORK/cycles.txt" || fail "extract cycles"

run again period "$WORK/g2.off" --json --quiet --cycles "$WORK/cycles.txt"
if expect_status again 0; then
  pycheck "--cycles with the computed cycles: identical Omega strings (all methods) and cycles" "$WORK/first.out" "$WORK/again.out" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["components"][0]
b = json.load(open(sys.argv[2]))["components"][0]
assert a["cycles"] == b["cycles"], "cycles differ"
assert a["intersection_matrix"] == b["intersection_matrix"]
assert a["period_matrix"] == b["period_matrix"], (a["period_matrix"], b["period_matrix"])
for m in a["methods"]:
    assert a["methods"][m]["period_matrix"] == b["methods"][m]["period_matrix"], m
PY
fi

# topology --cycles reports the same intersection matrix
run topo topology "$WORK/g2.off" --json --cycles "$WORK/cycles.txt"
if expect_status topo 0; then
  pycheck "topology --cycles: same cycles and J" "$WORK/first.out" "$WORK/topo.out" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["components"][0]
b = json.load(open(sys.argv[2]))["components"][0]
assert a["cycles"] == b["cycles"] and a["intersection_matrix"] == b["intersection_matrix"]
PY
fi

"$PY" "$CLI_DIR/pmcheck.py" transvect "$WORK/first.out" "$WORK/transvected.txt" || fail "build a_1 + b_1"
run trans period "$WORK/g2.off" --json --quiet --cycles "$WORK/transvected.txt"
if expect_status trans 0; then
  "$PY" "$CLI_DIR/pmcheck.py" schema "$WORK/trans.out" 2 && pass "a_1 + b_1 basis: schema (intersection J)" || fail "a_1 + b_1 basis: schema"
  "$PY" "$CLI_DIR/pmcheck.py" covariant "$WORK/first.out" "$WORK/trans.out" \
    && pass "a_1 + b_1 basis: Omega' = M.Omega (1e-10)" || fail "a_1 + b_1 basis: covariance"
fi

"$PY" "$CLI_DIR/pmcheck.py" swap "$WORK/first.out" "$WORK/swapped.txt" || fail "build swapped basis"
run swaptopo topology "$WORK/g2.off" --json --cycles "$WORK/swapped.txt"
if expect_status swaptopo 0; then
  pycheck "topology, a_1 <-> b_1: intersection matrix P J P^T reported" "$WORK/swaptopo.out" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["components"][0]
g = 2
J = [[(1 if k == i + g else -1 if i == k + g else 0) for k in range(2 * g)] for i in range(2 * g)]
perm = [g, 1, 0, 3]
assert c["intersection_matrix"] == [[J[perm[i]][perm[k]] for k in range(2 * g)] for i in range(2 * g)], c["intersection_matrix"]
PY
fi
run swap period "$WORK/g2.off" --json --quiet --cycles "$WORK/swapped.txt"
if expect_status swap "$(code_of bad_cycles)"; then
  grep -q "not a canonical symplectic basis" "$WORK/swap.err" && grep -q "\[0 0 -1 0\]" "$WORK/swap.err" \
    && pass "a_1 <-> b_1: period refuses it with bad_cycles and prints its intersection matrix" \
    || fail "a_1 <-> b_1: message should name the intersection matrix: $(head -c 400 "$WORK/swap.err")"
fi

# not a basis: a_1 twice (det C = 0); not closed: a walk whose vertices are not joined by edges
awk 'NR==2{print; print; next} NR==3{next} {print}' "$WORK/cycles.txt" > "$WORK/twice.txt"
run twice period "$WORK/g2.off" --cycles "$WORK/twice.txt"
expect_status twice "$(code_of bad_cycles)" && pass "a_1 twice -> bad_cycles: $(head -n1 "$WORK/twice.err" | head -c 200)"
printf '0 1 2 0\n' > "$WORK/nonsense.txt"
run nonsense period "$WORK/g2.off" --cycles "$WORK/nonsense.txt"
expect_status nonsense "$(code_of bad_cycles)" && grep -q "cycle 0" "$WORK/nonsense.err" \
  && pass "walk not along edges -> bad_cycles naming cycle 0" || fail "nonsense cycles: $(cat "$WORK/nonsense.err")"
printf '0 x 2\n' > "$WORK/garbage.txt"
run garbage period "$WORK/g2.off" --cycles "$WORK/garbage.txt"
expect_status garbage "$(code_of bad_cycles)" && grep -q "line 1" "$WORK/garbage.err" \
  && pass "non-numeric cycle file -> bad_cycles naming line 1" || fail "garbage cycles: $(cat "$WORK/garbage.err")"
finish
