# extrapolate and nested families (proofs/extrapolation.md): a torus of revolution R = 2, r = 1 at
# 8x4 .. 64x32 extrapolates to tau = i/sqrt 3 (up to SL(2, Z)) far better than its finest level,
# with an error estimate above the actual error; the JSON has the documented fields; a flat torus
# under --subdivide stays exact; generate hyperelliptic --faces hits its size within 20%; bad
# input gives usage errors.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run fam generate torus --R 2 --r 1 --n 8 --m 4 --levels 4 -o "$WORK/tor"
expect_status fam 0 && [ -f "$WORK/tor/level3_64x32.off" ] && pass "generate torus --levels 4" || fail "generate torus --levels 4"
run ext extrapolate "$WORK"/tor/level*.off --json
if expect_status ext 0; then
  if "$PY" - "$WORK/ext.out" <<'PYEOF'
import json, sys, math
d = json.load(open(sys.argv[1]))
for k in ("period_matrix", "error_estimate", "orders", "levels"):
    assert k in d, k
assert [l["faces"] for l in d["levels"]] == [64, 256, 1024, 4096]
assert all(len(l["transform"]) == 2 for l in d["levels"])
t = complex(float(d["period_matrix"]["re"][0][0]), float(d["period_matrix"]["im"][0][0]))
fin = d["levels"][-1]["period_matrix"]
tf = complex(float(fin["re"][0][0]), float(fin["im"][0][0]))
ex = 1j / math.sqrt(3)
def err(x):
    best = 1e9
    R = range(-6, 7)
    for a in R:
        for b in R:
            for c in R:
                for e in R:
                    if a * e - b * c == 1 and a + b * ex != 0:
                        best = min(best, abs((c + e * ex) / (a + b * ex) - x))
    return best
ee, ef = err(t), err(tf)
est = float(d["error_estimate"])
assert ee < 0.01 * ef, (ee, ef)
assert est >= ee, (est, ee)
PYEOF
  then pass "extrapolate: torus of revolution, 100x better than the finest level, estimate >= error"
  else fail "extrapolate: torus of revolution"; fi
fi

run flat generate flat-torus --tau-re 0.3 --tau-im 1.1 --n 3 --m 3 --jitter 0.1 -o "$WORK/flat.pmi"
echo '{"period_matrix": {"re": [["0.3"]], "im": [["1.1"]]}}' > "$WORK/flat_ref.json"
run exs extrapolate "$WORK/flat.pmi" --subdivide 2 --orders 2 --json
if expect_status exs 0 && "$PY" -c "
import json; d=json.load(open('$WORK/exs.out'))
assert [l['faces'] for l in d['levels']] == [18, 72, 288], d['levels']
"; then pass "extrapolate --subdivide 2: levels 18, 72, 288 faces"; else fail "extrapolate --subdivide"; fi
cp "$WORK/exs.out" "$WORK/exs.json"
run cmpf compare "$WORK/exs.json" "$WORK/flat_ref.json" --json
if expect_status cmpf 0 && "$PY" -c "
import json; d=json.load(open('$WORK/cmpf.out')); assert float(d['distance']) < 1e-9, d['distance']
"; then pass "flat torus subdivided and extrapolated: still tau = 0.3 + 1.1i"; else fail "flat torus subdivided"; fi

run psub period "$WORK/flat.pmi" --subdivide 1 --json --quiet
if expect_status psub 0 && "$PY" -c "
import json; c=json.load(open('$WORK/psub.out'))['components'][0]
assert c['faces'] == 72, c['faces']
"; then pass "period --subdivide 1: 4x the faces"; else fail "period --subdivide"; fi
cp "$WORK/psub.out" "$WORK/psub.json"
run cmpp compare "$WORK/psub.json" "$WORK/flat_ref.json" --json
if expect_status cmpp 0 && "$PY" -c "
import json; d=json.load(open('$WORK/cmpp.out')); assert float(d['distance']) < 1e-9, d['distance']
"; then pass "period --subdivide 1 of a flat torus: tau = 0.3 + 1.1i"; else fail "period --subdivide: tau"; fi

run hyp generate hyperelliptic --branch "0,0;1,0;2,0;3,0;5,0" --faces 3000 -o "$WORK/h.pmi"
if expect_status hyp 0 && grep -q "faces" "$WORK/hyp.err"; then
  F=$(sed -n 's/.*, \([0-9]*\) faces).*/\1/p' "$WORK/hyp.err")
  [ "$F" -ge 2400 ] && [ "$F" -le 3600 ] && pass "generate hyperelliptic --faces 3000: $F faces" || fail "faces $F"
else fail "generate hyperelliptic --faces"; fi
run hinf generate hyperelliptic --branch "0,0;1,0;2,0;inf" --faces 1000 -o "$WORK/hinf.pmi"
expect_status hinf 0 && pass "generate hyperelliptic with inf" || fail "generate hyperelliptic with inf"
run top topology "$WORK/hinf.pmi" --json
"$PY" -c "import json; d=json.load(open('$WORK/top.out')); assert d['components'][0]['genus']==1" && pass "0, 1, 2, inf: genus 1" || fail "genus of 0,1,2,inf"

USAGE=$(code_of usage)
run bad1 extrapolate "$WORK/tor/level1_16x8.off" "$WORK/tor/level0_8x4.off"
expect_status bad1 "$USAGE" && pass "extrapolate: levels out of order is a usage error" || fail "order check"
run bad2 generate hyperelliptic --branch "0,0;1,0;inf;inf" --faces 1000 -o "$WORK/x.pmi"
expect_status bad2 "$USAGE" && pass "generate hyperelliptic: inf twice is a usage error" || fail "inf twice"
run bad3 extrapolate "$WORK/tor/level0_8x4.off" --orders 2,x
expect_status bad3 "$USAGE" && pass "extrapolate: bad --orders" || fail "bad --orders"
finish
