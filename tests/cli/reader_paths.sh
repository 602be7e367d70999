# `period` (not only `validate`) through every reader path, at double and at 128 bits.
# Intrinsic: a 3 x 3 flat torus tau = 0.3 + 1.7i written as L2=p/q (the generator), L2=<decimal>
# and L=<decimal> (issue 8: L= used to fail in `period`); the flat torus is reproduced exactly
# (proofs/flat-torus.md), so tau must come out to 1e-12 (the decimals carry 17 digits).
# Embedded: one torus of revolution and one genus-2 surface written as OFF, OBJ, PLY binary, PLY
# ascii (same doubles, same numbering: the period matrices must be the same decimal strings), STL
# ascii and STL binary. STL numbers its welded vertices by first occurrence, so each STL is compared
# with an OFF of the same coordinates in that numbering (binary: the float-rounded ones): again the
# same decimal strings; and V, E, F, genus equal the original's. The torus of revolution (R = 2,
# r = 1) has tau = i/sqrt(3) (reduced: i sqrt(3)), within 1e-2 on the 48 x 24 grid.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

# ---- intrinsic
run gen_flat generate flat-torus --tau-re 0.3 --tau-im 1.7 --n 3 --m 3 -o "$WORK/flat_pq.pmi"
if expect_status gen_flat 0; then
  "$PY" - "$WORK" <<'EOF'
import re, sys
from fractions import Fraction
from decimal import Decimal, getcontext
getcontext().prec = 40
work = sys.argv[1]
text = open(work + "/flat_pq.pmi").read()
def l2_decimal(m):
    q = Fraction(m.group(1))
    return "L2=" + format(Decimal(q.numerator) / Decimal(q.denominator), ".17g")
def l_decimal(m):
    q = Fraction(m.group(1))
    return "L=" + format((Decimal(q.numerator) / Decimal(q.denominator)).sqrt(), ".17g")
assert "L2=" in text
open(work + "/flat_l2dec.pmi", "w").write(re.sub(r"L2=(\S+)", l2_decimal, text))
open(work + "/flat_L.pmi", "w").write(re.sub(r"L2=(\S+)", l_decimal, text))
EOF
  grep -q "^e .* L=0\.[0-9]\{10,\}" "$WORK/flat_L.pmi" || fail "flat_L.pmi has no L=<decimal> edges"
  for form in pq l2dec L; do
    for prec in double 128; do
      tag="flat_${form}_$prec"
      run "$tag" period "$WORK/flat_$form.pmi" --json --quiet --precision $prec
      expect_status "$tag" 0 || continue
      if out="$("$PY" "$CLI_DIR/pmcheck.py" taured "$WORK/$tag.out" 0.3 1.7 1e-12 energy 2>&1)"; then
        pass "period of the 3x3 flat torus (edges as $form, precision $prec): tau = 0.3 + 1.7i to 1e-12"
      else
        fail "$tag: $out"
      fi
    done
  done
fi

# ---- embedded: the same surface through every embedded reader
# write_formats BASE: from BASE.off writes BASE_ascii.ply, BASE_ascii.stl, BASE_binary.stl (float
# corners), and BASE_stl.off / BASE_f32.off: the OFF in the STL's first-occurrence numbering, with
# the same (float-rounded) coordinates.
write_formats() {
  "$PY" - "$1" <<'EOF'
import struct, sys
base = sys.argv[1]
tok = open(base + ".off").read().split()
assert tok[0] == "OFF"
V, F = int(tok[1]), int(tok[2])
pos = [tok[4 + 3 * v: 7 + 3 * v] for v in range(V)]
at = 4 + 3 * V
faces = []
for f in range(F):
    assert tok[at] == "3"
    faces.append([int(x) for x in tok[at + 1: at + 4]])
    at += 4
with open(base + "_ascii.ply", "w") as out:
    out.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\n"
              "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (V, F))
    for p in pos: out.write(" ".join(p) + "\n")
    for f in faces: out.write("3 %d %d %d\n" % tuple(f))
with open(base + "_ascii.stl", "w") as out:
    out.write("solid test\n")
    for f in faces:
        out.write("facet normal 0 0 0\nouter loop\n")
        for v in f: out.write("vertex " + " ".join(pos[v]) + "\n")
        out.write("endloop\nendfacet\n")
    out.write("endsolid test\n")
f32 = [[repr(struct.unpack("<f", struct.pack("<f", float(x)))[0]) for x in p] for p in pos]
with open(base + "_binary.stl", "wb") as out:
    out.write(b"solid but binary".ljust(80, b" ") + struct.pack("<I", F))
    for f in faces:
        out.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *map(float, f32[v])) for v in f) + b"\0\0")
first = {}
for f in faces:
    for v in f: first.setdefault(v, len(first))
order = sorted(first, key=first.get)
for name, coords in (("_stl.off", pos), ("_f32.off", f32)):
    with open(base + name, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(order), F))
        for v in order: out.write(" ".join(coords[v]) + "\n")
        for f in faces: out.write("3 %d %d %d\n" % tuple(first[v] for v in f))
EOF
}

# omega FILE: the energy period matrix of component 0 as one line of decimal strings
omega() { "$PY" -c 'import json,sys; c=json.load(open(sys.argv[1]))["components"][0]; print(json.dumps(c["period_matrix"]), c["vertices"], c["edges"], c["faces"], c["genus"])' "$1"; }

counts() { "$PY" -c 'import json,sys; c=json.load(open(sys.argv[1]))["components"][0]; print(c["vertices"], c["edges"], c["faces"], c["genus"])' "$1"; }

check_surface() {  # NAME GENERATE-ARGS...
  local name="$1"
  shift
  run "gen_$name" generate "$@" -o "$WORK/$name.off"
  expect_status "gen_$name" 0 || return
  run "gen_${name}_obj" generate "$@" -o "$WORK/$name.obj"
  run "gen_${name}_ply" generate "$@" -o "$WORK/$name.ply"
  write_formats "$WORK/$name" || { fail "$name: could not write the other formats"; return; }
  for prec in double 128; do
    local ref=""
    for file in "$name.off" "$name.obj" "$name.ply" "${name}_ascii.ply"; do
      tag="${file//./_}_$prec"
      run "$tag" period "$WORK/$file" --json --quiet --precision $prec
      expect_status "$tag" 0 || continue
      got="$(omega "$WORK/$tag.out")"
      if [ -z "$ref" ]; then
        ref="$got"
        pass "$name ($prec): OFF gives $(cut -c1-60 <<<"$got")..."
      elif [ "$got" = "$ref" ]; then
        pass "$name ($prec): $file gives the OFF's period matrix, V, E, F and genus, digit for digit"
      else
        fail "$name ($prec): $file differs from the OFF: $got vs $ref"
      fi
    done
    for pair in "ascii.stl:stl.off" "binary.stl:f32.off"; do
      stl="${name}_${pair%%:*}" off="${name}_${pair##*:}"
      run "${stl//./_}_$prec" period "$WORK/$stl" --json --quiet --precision $prec
      run "${off//./_}_$prec" period "$WORK/$off" --json --quiet --precision $prec
      expect_status "${stl//./_}_$prec" 0 && expect_status "${off//./_}_$prec" 0 || continue
      a="$(omega "$WORK/${stl//./_}_$prec.out")" b="$(omega "$WORK/${off//./_}_$prec.out")"
      if [ "$a" = "$b" ]; then
        pass "$name ($prec): $stl (welded) gives the period matrix of $off digit for digit"
      else
        fail "$name ($prec): $stl differs from $off: $a vs $b"
      fi
      if [ "$(counts "$WORK/${stl//./_}_$prec.out")" = "$(counts "$WORK/${name}_off_$prec.out")" ]; then
        pass "$name ($prec): $stl has the V, E, F and genus of the original OFF"
      else
        fail "$name ($prec): $stl: V E F genus differ from the original OFF"
      fi
      grep -q "welded" "$WORK/${stl//./_}_$prec.out" && pass "$name: the STL notes say how many corners were welded" \
        || fail "$name: no welding note in the STL result"
    done
  done
}

check_surface torus torus --n 48 --m 24
for file in torus_off_double torus_ascii_stl_128 torus_binary_stl_double; do
  [ -f "$WORK/$file.out" ] || continue
  if out="$("$PY" "$CLI_DIR/pmcheck.py" taured "$WORK/$file.out" 0 1.7320508075688772 1e-2 energy 2>&1)"; then
    pass "torus of revolution ($file): tau = i/sqrt(3) to 1e-2"
  else
    fail "torus of revolution ($file): $out"
  fi
done
check_surface genus2 genus --genus 2 --resolution 6

# generate writes binary STL by extension; --weld-tolerance welds corners that differ in the last bits
run gen_stl generate genus --genus 2 --resolution 6 -o "$WORK/g2.stl"
run topo_gen_stl topology "$WORK/g2.stl" --json
run topo_gen_off topology "$WORK/genus2.off" --json
if expect_status gen_stl 0 && expect_status topo_gen_stl 0 && expect_status topo_gen_off 0; then
  [ "$(counts "$WORK/topo_gen_stl.out")" = "$(counts "$WORK/topo_gen_off.out")" ] \
    && pass "generate -o .stl (binary) reads back with the OFF's V, E, F and genus" || fail "generate -o .stl: counts differ"
fi
"$PY" - "$WORK/genus2_ascii.stl" "$WORK/jittered.stl" <<'EOF2'
import sys
k = 0
out = []
for line in open(sys.argv[1]):
    w = line.split()
    if w and w[0] == "vertex":
        d = (k % 7) * 1e-12
        k += 1
        line = "vertex %.17g %.17g %.17g\n" % (float(w[1]) + d, float(w[2]) - d, float(w[3]) + d)
    out.append(line)
open(sys.argv[2], "w").write("".join(out))
EOF2
run topo_jit topology "$WORK/jittered.stl" --json --weld-tolerance 1e-10
if expect_status topo_jit 0; then
  [ "$(counts "$WORK/topo_jit.out")" = "$(counts "$WORK/topo_gen_off.out")" ] \
    && pass "--weld-tolerance 1e-10 welds a jittered STL back to the OFF's V, E, F and genus" \
    || fail "--weld-tolerance: counts $(counts "$WORK/topo_jit.out") vs $(counts "$WORK/topo_gen_off.out")"
fi
run topo_jit_exact topology "$WORK/jittered.stl" --json
[ "$RC" -ne 0 ] || [ "$(counts "$WORK/topo_jit_exact.out")" != "$(counts "$WORK/topo_gen_off.out")" ] \
  && pass "without a tolerance the jittered corners stay apart" || fail "exact welding merged jittered corners"
finish
