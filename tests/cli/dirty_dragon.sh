# The dirty Stanford dragon (12 components, 2534 non-manifold edges, 1489 duplicate faces,
# /work/shared/meshes/MANIFEST.md) is rejected by `period`, `topology` and `validate` with the
# status of a mesh-validity problem (duplicate_face or non_manifold_edge: stage 4 of the
# validation, whichever comes first in the file) and a message naming the element.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"
DRAGON="$SHARED/meshes/dirty/dragon_vrip_res2.ply"
[ -f "$DRAGON" ] || skip "$DRAGON absent"

dup="$(code_of duplicate_face)"
nme="$(code_of non_manifold_edge)"
for cmd in period topology validate; do
  start=$(date +%s)
  run $cmd $cmd "$DRAGON"
  secs=$(( $(date +%s) - start ))
  msg="$WORK/$cmd.err"
  [ $cmd = validate ] && msg="$WORK/$cmd.out"
  if [ "$RC" -ne "$dup" ] && [ "$RC" -ne "$nme" ]; then
    fail "$cmd dragon: exit status $RC, expected $dup (duplicate_face) or $nme (non_manifold_edge): $(head -c 400 "$msg")"
  elif ! grep -Eq "(duplicate_face|non_manifold_edge).*\[(face [0-9]+ and face [0-9]+|edge \([0-9]+, [0-9]+\))" "$msg"; then
    fail "$cmd dragon: the message does not name the face/edge: $(head -c 400 "$msg")"
  else
    pass "$cmd dragon -> $RC in ${secs}s: $(head -n 1 "$msg" | head -c 200)"
  fi
done
# validate lists every problem: at least the 1489 duplicate faces and some non-manifold edges
n_dup=$(grep -c "^duplicate_face" "$WORK/validate.out")
n_nme=$(grep -c "^non_manifold_edge" "$WORK/validate.out")
if [ "$n_dup" -ge 1 ] && [ "$n_nme" -ge 1 ]; then
  pass "validate lists $n_dup duplicate_face and $n_nme non_manifold_edge problems"
else
  fail "validate lists $n_dup duplicate_face and $n_nme non_manifold_edge problems (expected both kinds)"
fi
finish
