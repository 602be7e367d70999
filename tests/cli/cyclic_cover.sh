# `generate cyclic`: y^n = prod (x - e_k)^{a_k} as an n-sheeted cover of the sphere
# (proofs/reference-surfaces.md, "Cyclic covers of the sphere"). The Fermat and Klein quartics come
# out closed, connected, orientable, of genus 3 (Riemann-Hurwitz) with about --faces faces; the
# Klein quartic's modulus is exact on any mesh (C5), so two resolutions agree to 1e-10 under
# `compare`; n = 2 writes the same file as `generate hyperelliptic`; a --levels family is nested
# (face counts x4) and --level k writes its k-th member; usage errors (gcd, duplicates, too few points, inf unbranched) exit 2 naming the
# offending point.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"
USAGE=$(code_of usage)

run fermat generate cyclic --sheets 4 --branch "1,0;0,1;-1,0;0,-1" --faces 6000 -o "$WORK/fermat.pmi"
run klein generate cyclic --sheets 7 --branch "0,0;1,0" --exponents 1,2 --faces 6000 -o "$WORK/klein.pmi"
run klein2 generate cyclic --sheets 7 --branch "0,0;1,0;inf" --exponents 1,2,4 --faces 25000 -o "$WORK/klein2.pmi"
for m in fermat klein klein2; do
  expect_status $m 0 || finish
  run p_$m period "$WORK/$m.pmi" --json --quiet
  expect_status p_$m 0 || continue
  target=6000
  [ $m = klein2 ] && target=25000
  pycheck "$m: closed, connected, orientable, genus 3, faces within 20% of $target" "$WORK/p_$m.out" $target <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert len(r["components"]) == 1, len(r["components"])
c = r["components"][0]
assert c["orientable"] and c["boundary_loops"] == 0 and c["genus"] == 3, (c["genus"], c["boundary_loops"])
assert abs(c["faces"] / float(sys.argv[2]) - 1) <= 0.2, c["faces"]
PY
done
cp "$WORK/p_klein.out" "$WORK/k1.json"
cp "$WORK/p_klein2.out" "$WORK/k2.json"
run same compare "$WORK/k1.json" "$WORK/k2.json" --json --tol 1e-10
if expect_status same 0; then
  pycheck "Klein quartic: exact at every resolution (distance <= 1e-10)" "$WORK/same.out" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["equivalent"] is True and float(r["distance"]) <= 1e-10, r["distance"]
PY
fi

run c2 generate cyclic --sheets 2 --branch "0,0;1,0;2,0" --faces 3000 -o "$WORK/c2.pmi"
run h2 generate hyperelliptic --branch "0,0;1,0;2,0" --faces 3000 -o "$WORK/h2.pmi"
if expect_status c2 0 && expect_status h2 0; then
  cmp -s "$WORK/c2.pmi" "$WORK/h2.pmi" && pass "n = 2: the hyperelliptic file, byte for byte" || fail "n = 2 differs from hyperelliptic"
fi

run fam generate cyclic --sheets 3 --branch "0,0;1,0" --faces 20000 --levels 3 -o "$WORK/fam"
if expect_status fam 0; then
  n=$(ls "$WORK/fam" | wc -l)
  [ "$n" -eq 3 ] && pass "--levels 3 writes 3 files" || fail "--levels 3 wrote $n files"
  grep -o "([0-9]* vertices, [0-9]* faces)" "$WORK/fam.err" | awk '{print $3}' > "$WORK/faces.txt"
  "$PY" - "$WORK/faces.txt" <<'PY' && pass "family face counts grow x4 up to about 20000" || fail "family face counts: $(cat "$WORK/faces.txt")"
import sys
f = [int(x) for x in open(sys.argv[1]).read().split()]
assert len(f) == 3 and f[1] == 4 * f[0] and f[2] == 4 * f[1] and abs(f[2] / 20000 - 1) <= 0.2, f
PY
fi

run one generate cyclic --sheets 3 --branch "0,0;1,0" --faces 20000 --levels 3 --level 2 -o "$WORK/one.pmi"
if expect_status one 0; then
  cmp -s "$WORK/one.pmi" "$WORK/fam/level2.pmi" && pass "--level 2 writes the family's level 2, byte for byte" \
    || fail "--level 2 differs from the family's level2.pmi"
fi
run badlevel generate cyclic --sheets 3 --branch "0,0;1,0" --faces 20000 --levels 3 --level 3 -o "$WORK/x.pmi"
[ "$RC" -eq "$USAGE" ] && pass "--level outside the family: usage error" || fail "--level 3 of 3: status $RC"

# usage errors: name the offending point
bad() {  # bad NAME EXPECTED-TEXT ARGS...
  local name="$1" text="$2"
  shift 2
  run "$name" generate cyclic "$@" -o "$WORK/$name.pmi"
  if [ "$RC" -eq "$USAGE" ] && grep -q -- "$text" "$WORK/$name.err"; then
    pass "$name: usage error naming $text"
  else
    fail "$name: status $RC, stderr $(head -c 300 "$WORK/$name.err")"
  fi
}
bad gcd "1,0" --sheets 4 --branch "0,0;1,0;2,0" --exponents 1,2,1 --faces 3000
bad gcd_inf "inf" --sheets 6 --branch "0,0;1,0" --faces 3000
bad duplicate "distinct" --sheets 3 --branch "0,0;1,0;0,0" --faces 3000
bad few "genus 0" --sheets 3 --branch "0,0" --faces 3000
bad inf_unbranched "inf" --sheets 4 --branch "1,0;0,1;-1,0;0,-1;inf" --faces 3000
bad no_sheets "sheets" --branch "0,0;1,0" --faces 3000
bad exponent_text "exponents" --sheets 3 --branch "0,0;1,0" --exponents 1,x --faces 3000
finish
