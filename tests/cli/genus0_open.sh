# Genus 0 and open surfaces. A closed genus-0 mesh (octahedron) has the empty period matrix and
# exits 0. An open mesh is doubled by default; with --no-double it fails with open_surface. The
# doubled annulus r1 <= |z| <= r2 has tau = i log(r2/r1)/pi (proofs/reference-surfaces.md), and
# in the mirror-adapted basis Re Omega = 0 exactly in exact arithmetic.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run octa period "$DATA/cli/octahedron.off" --json
if expect_status octa 0; then
  pycheck "octahedron: genus 0, empty period matrix, sphere homology" "$WORK/octa.out" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["components"][0]
assert (c["vertices"], c["edges"], c["faces"]) == (6, 12, 8), c
assert c["genus"] == 0 and c["euler_characteristic"] == 2 and c["boundary_loops"] == 0
assert c["betti"] == [1, 0, 1] and c["torsion"] == [[], [], []], (c["betti"], c["torsion"])
assert c["period_matrix"] == {"re": [], "im": []}, c["period_matrix"]
assert c["cycles"] == [] and c["intersection_matrix"] == []
for m in ("energy", "gwy"):
    assert c["methods"][m]["period_matrix"] == {"re": [], "im": []}, m
PY
fi
run octa_text period "$DATA/cli/octahedron.off"
expect_status octa_text 0 && grep -q "empty (genus 0)" "$WORK/octa_text.out" && pass "octahedron report: empty" \
  || fail "octahedron report: $(cat "$WORK/octa_text.out")"

run square_nd period "$DATA/cli/square.off" --no-double
if expect_status square_nd "$(code_of open_surface)"; then
  grep -q "open_surface" "$WORK/square_nd.err" && grep -q "component 0" "$WORK/square_nd.err" \
    && pass "square --no-double -> open_surface naming the component" || fail "square --no-double message: $(cat "$WORK/square_nd.err")"
fi
run square period "$DATA/cli/square.off" --json
if expect_status square 0; then
  pycheck "square (a disk): doubled to a sphere, empty period matrix" "$WORK/square.out" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["components"][0]
assert c["boundary_loops"] == 1 and c["genus"] == 0 and c["double_genus"] == 0, c
assert c["period_matrix"] == {"re": [], "im": []}
PY
fi

run gen_annulus generate annulus --r1 1 --r2 2 --n 8 --m 48 -o "$WORK/annulus.off"
if expect_status gen_annulus 0; then
  run ann_nd period "$WORK/annulus.off" --no-double
  expect_status ann_nd "$(code_of open_surface)" && pass "annulus --no-double -> open_surface"
  run ann period "$WORK/annulus.off" --json
  if expect_status ann 0; then
    "$PY" "$CLI_DIR/pmcheck.py" schema "$WORK/ann.out" 0 && pass "doubled annulus: schema" || fail "doubled annulus: schema"
    pycheck "doubled annulus: genus 1, Re tau = 0 (1e-12), Im tau = log 2 / pi (1e-2)" "$WORK/ann.out" <<'PY'
import json, math, sys
c = json.load(open(sys.argv[1]))["components"][0]
assert c["boundary_loops"] == 2 and c["double_genus"] == 1, c
t = complex(float(c["period_matrix"]["re"][0][0]), float(c["period_matrix"]["im"][0][0]))
assert abs(t.real) <= 1e-12, t
assert abs(t.imag - math.log(2) / math.pi) <= 1e-2, (t, math.log(2) / math.pi)
print("doubled annulus tau = %r, exact %r" % (t, 1j * math.log(2) / math.pi))
PY
  fi
fi
finish
