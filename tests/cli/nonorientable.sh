# Non-orientable meshes: `period` refuses them with non_orientable (no period matrix exists);
# `topology` reports their homology: Klein bottle H = (Z, Z + Z/2, 0), real projective plane
# (Z, Z/2, 0), Moebius strip (Z, Z, 0) with one boundary loop; genus null, the non-orientable
# genus 2 - chi - b.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"
no="$(code_of non_orientable)"

# file | chi | boundary loops | non-orientable genus | betti | torsion
cases="
cli/klein_bottle.off|0|0|2|[1, 1, 0]|[[], [2], []]
cli/projective_plane.off|1|0|1|[1, 0, 0]|[[], [2], []]
broken/mobius.off|0|1|1|[1, 1, 0]|[[], [], []]
"
while IFS='|' read -r file chi nb ng betti torsion; do
  [ -n "$file" ] || continue
  tag="$(basename "$file" .off)"
  run period_$tag period "$DATA/$file"
  if expect_status period_$tag "$no"; then
    grep -q "non_orientable" "$WORK/period_$tag.err" && pass "period $file -> non_orientable" \
      || fail "period $file: message $(cat "$WORK/period_$tag.err")"
  fi
  run topo_$tag topology "$DATA/$file" --json
  expect_status topo_$tag 0 || continue
  pycheck "topology $file: chi $chi, b $nb, non-orientable genus $ng, betti $betti, torsion $torsion" \
    "$WORK/topo_$tag.out" "$chi" "$nb" "$ng" "$betti" "$torsion" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["components"]
assert len(c) == 1, len(c)
c = c[0]
chi, nb, ng = int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
betti, torsion = json.loads(sys.argv[5]), json.loads(sys.argv[6])
assert c["orientable"] is False, c["orientable"]
assert c["genus"] is None, c["genus"]
assert c["euler_characteristic"] == chi == c["vertices"] - c["edges"] + c["faces"], c
assert c["boundary_loops"] == nb == len(c["boundary"]), c
assert c["nonorientable_genus"] == ng, c["nonorientable_genus"]
assert c["betti"] == betti, c["betti"]
assert [[int(x) for x in t] for t in c["torsion"]] == torsion, c["torsion"]
assert c["cycles"] == [] and c["intersection_matrix"] == [], "no symplectic basis on a non-orientable surface"
PY
  run text_$tag topology "$DATA/$file"
  expect_status text_$tag 0 && grep -q "NON-orientable" "$WORK/text_$tag.out" && pass "topology $file report" \
    || fail "topology $file report: $(head -c 300 "$WORK/text_$tag.out")"
done <<<"$cases"

# Klein bottle: the Moebius boundary is one loop through every boundary edge
pycheck "Moebius strip: the boundary loop is a closed list of 5 vertices" "$WORK/topo_mobius.out" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["components"][0]
loop = c["boundary"][0]
core = loop[:-1] if loop[0] == loop[-1] else loop
assert len(core) == 5 and len(set(core)) == 5, loop
PY
finish
