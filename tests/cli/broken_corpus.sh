# Every file of tests/data/broken fails `period` and `validate` with its own exit status (the
# ErrorCode value from lib/core/error.hpp, as expected by tests/mesh/test_validation.cpp) and an
# error message on stderr naming the offending element; nothing crashes (no status 1 or signal).
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

# file | ErrorCode name | text that must occur in the message (the element)
cases='
empty.off|empty_file|
truncated.off|truncated_file|vertex 2
truncated.obj|truncated_file|face 0
truncated_ascii.ply|truncated_file|face 0
truncated_binary.ply|truncated_file|face 0
bad_token.off|bad_token|line 4
index_out_of_range.off|index_out_of_range|face 0 (vertex index 7)
quad_face.off|non_triangular_face|face 0
repeated_index.off|repeated_index|face 0
duplicate_face.off|duplicate_face|face 1 and face 4
nan_coordinate.off|non_finite_coordinate|vertex 1
inf_coordinate.obj|non_finite_coordinate|vertex 3
zero_area.off|degenerate_face|face 1
non_manifold_edge.off|non_manifold_edge|edge (0, 1)
non_manifold_vertex.off|non_manifold_vertex|vertex 0
mobius.off|non_orientable|face
huge_count.off|count_too_large|header
huge_count.ply|count_too_large|element vertex
bad_triangle.pmi|degenerate_face|face 0
unchained.pmi|bad_token|face 0
invalid_length.pmi|invalid_length|edge 1
stl_bad_size.stl|bad_token|byte 184
stl_huge_count.stl|count_too_large|header
stl_truncated.stl|truncated_file|facet 1
stl_quad_facet.stl|non_triangular_face|facet 1
stl_bad_token.stl|bad_token|line 4
stl_nan.stl|non_finite_coordinate|facet 0
'
seen=0
while IFS='|' read -r file name element; do
  [ -n "$file" ] || continue
  seen=$((seen + 1))
  path="$DATA/broken/$file"
  [ -f "$path" ] || { fail "$file: missing from tests/data/broken"; continue; }
  want="$(code_of "$name")"
  for cmd in period validate topology; do
    tag="${cmd}_${file//./_}"
    run "$tag" "$cmd" "$path"
    [ "$cmd" = topology ] && [ "$name" = non_orientable ] && continue  # topology accepts it (see nonorientable.sh)
    if [ "$RC" -ne "$want" ]; then
      fail "$cmd $file: exit status $RC, expected $want ($name); stderr: $(head -c 300 "$WORK/$tag.err")$(head -c 300 "$WORK/$tag.out")"
      continue
    fi
    # period/topology print the error on stderr; validate lists the problems on stdout
    msgfile="$WORK/$tag.err"
    [ "$cmd" = validate ] && msgfile="$WORK/$tag.out"
    if [ -n "$element" ] && ! grep -qF -- "$element" "$msgfile"; then
      fail "$cmd $file: the message does not name '$element': $(head -c 300 "$msgfile")"
      continue
    fi
    if ! grep -qF -- "$name" "$msgfile"; then
      fail "$cmd $file: the message does not name the problem '$name': $(head -c 300 "$msgfile")"
      continue
    fi
    pass "$cmd $file -> $want ($name), names '$element'"
  done
done <<<"$cases"

# The corpus is complete: every file in tests/data/broken is listed above or loads (repairable).
for path in "$DATA"/broken/*; do
  [ -f "$path" ] || continue
  file="$(basename "$path")"
  if ! grep -q "^$file|" <<<"$cases"; then
    run extra_$seen period "$path" --quiet
    case "$RC" in
      0) pass "$file: not in the table, loads (a repair)";;
      *) fail "$file: not in the table of expected codes, exit status $RC";;
    esac
    seen=$((seen + 1))
  fi
done

# The repairable one: an octahedron with one face reversed is reoriented, with a note.
run reoriented period "$DATA/broken/inconsistent_orientation.off" --json
if expect_status reoriented 0; then
  pycheck "inconsistent_orientation.off: repaired, genus 0, note names the face" "$WORK/reoriented.out" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["components"][0]
assert c["genus"] == 0 and c["euler_characteristic"] == 2, c
assert any("reoriented 1 faces" in n for n in c["notes"]), c["notes"]
assert c["period_matrix"] == {"re": [], "im": []}, c["period_matrix"]
PY
fi
finish
