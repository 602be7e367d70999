# period --subdivide K --graded: graded subdivision towards cone points above 2 pi (proofs/extrapolation.md
# §5): four times the faces per level, the same topology, a certified enclosure inside the unsubdivided
# one; --graded without --subdivide is a usage error.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run gen generate genus --genus 2 --resolution 4 -o "$WORK/g2.off"
expect_status gen 0 || finish
run bare period "$WORK/g2.off" --graded --quiet
expect_status bare "$(code_of usage)" && grep -q -- "--graded needs --subdivide" "$WORK/bare.err" \
  && pass "--graded without --subdivide: usage error" || fail "--graded without --subdivide"
run xbare extrapolate "$WORK/g2.off" --graded --json
expect_status xbare "$(code_of usage)" && pass "extrapolate --graded without --subdivide: usage error" || fail "extrapolate --graded"
run xg extrapolate "$WORK/g2.off" --subdivide 2 --graded --json
if expect_status xg 0; then
  "$PY" - "$WORK/xg.out" <<'PY' && pass "extrapolate --subdivide 2 --graded: levels F, 4F, 16F" || fail "extrapolate graded levels"
import json, sys
d = json.load(open(sys.argv[1]))
f = [l["faces"] for l in d["levels"]]
assert f == [f[0], 4 * f[0], 16 * f[0]], f
PY
fi
run k0 period "$WORK/g2.off" --certify --json --quiet
run k1 period "$WORK/g2.off" --subdivide 1 --graded --certify --json --quiet
if expect_status k0 0 && expect_status k1 0; then
  "$PY" - "$WORK/k0.out" "$WORK/k1.out" <<'PY' && pass "graded level: 4F faces, same genus, nested enclosure" || fail "graded level"
import json, sys
a, b = (json.load(open(p))["components"][0] for p in sys.argv[1:])
assert b["faces"] == 4 * a["faces"] and b["genus"] == a["genus"] == 2
for x, y in zip(a["certify"]["im_diagonal"], b["certify"]["im_diagonal"]):
    assert float(x["lower"]) <= float(y["lower"]) <= float(y["upper"]) <= float(x["upper"]), (x, y)
PY
fi
finish
