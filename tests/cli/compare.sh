# `compare`: a result compared with itself is equivalent (exit 0, --json "equivalent": true,
# distance 0); flat tori with tau and tau + 1, and tau and -1/tau (the same lattice) are
# equivalent; different moduli are not (exit 1).
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run gen generate default -o "$WORK/g2.off"
run res period "$WORK/g2.off" --json --quiet
expect_status res 0 || finish
cp "$WORK/res.out" "$WORK/g2.json"
run self compare "$WORK/g2.json" "$WORK/g2.json" --json
if expect_status self 0; then
  pycheck "compare A A: equivalent, not mirror, distance 0, transform symplectic" "$WORK/self.out" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["equivalent"] is True and r["mirror"] is False, r
assert float(r["distance"]) <= 1e-12, r["distance"]
M = [[int(x) for x in row] for row in r["transform"]]
g = 2
J = [[(1 if k == i + g else -1 if i == k + g else 0) for k in range(2 * g)] for i in range(2 * g)]
mt = [list(x) for x in zip(*M)]
mul = lambda a, b: [[sum(a[i][t] * b[t][k] for t in range(len(b))) for k in range(len(b[0]))] for i in range(len(a))]
assert mul(mul(mt, J), M) == J, M
PY
fi
run self_text compare "$WORK/g2.json" "$WORK/g2.json"
expect_status self_text 0 && grep -q "^equivalent" "$WORK/self_text.out" && pass "compare report: equivalent" \
  || fail "compare report: $(cat "$WORK/self_text.out")"

# A mesh and its JSON (compare computes the mesh's period matrix itself)
run mesh_vs_json compare "$WORK/g2.off" "$WORK/g2.json" --json
expect_status mesh_vs_json 0 && pass "compare MESH JSON-of-MESH: equivalent"

gen_flat() { run "gen_$1" generate flat-torus --tau-re "$2" --tau-im "$3" --n 6 --m 6 -o "$WORK/$1.pmi" \
  && run "res_$1" period "$WORK/$1.pmi" --json --quiet && cp "$WORK/res_$1.out" "$WORK/$1.json"; }
gen_flat t 0.3 1.7
gen_flat t1 1.3 1.7
# -1/tau for tau = 0.3 + 1.7i: (-0.3 + 1.7i)/2.98 = -15/149 + (85/149) i, exactly
gen_flat tinv -15/149 85/149
gen_flat other 0.3 1.9
run t_t1 compare "$WORK/t.json" "$WORK/t1.json" --json
expect_status t_t1 0 && pass "tau ~ tau + 1"
run t_tinv compare "$WORK/t.json" "$WORK/tinv.json" --json
expect_status t_tinv 0 && pass "tau ~ -1/tau"
run t_other compare "$WORK/t.json" "$WORK/other.json" --json
if expect_status t_other 1; then
  pycheck "0.3+1.7i vs 0.3+1.9i: not equivalent" "$WORK/t_other.out" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["equivalent"] is False, r
PY
fi
finish
