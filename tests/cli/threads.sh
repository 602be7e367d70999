# Threads (issue 9, goal 4): the JSON reports the thread counts; --threads 1 and 2 agree to the
# correct digits the run states (the BLAS thread count may change the last bits of the double
# factor); with --deterministic (BLAS pinned to one thread; the library's own loops reduce in a
# fixed order) the bits do not depend on --threads; PM_THREADS is the environment's say when
# --threads is absent.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run gen generate genus --genus 2 --resolution 16 -o "$WORK/g2.off"
expect_status gen 0 || finish
for t in 1 2; do
  run "t$t" period "$WORK/g2.off" --json --quiet --threads "$t"
  expect_status "t$t" 0 || finish
  run "d$t" period "$WORK/g2.off" --json --quiet --threads "$t" --deterministic
  expect_status "d$t" 0 || finish
done
PM_THREADS=1 run env1 period "$WORK/g2.off" --json --quiet
expect_status env1 0 || finish

"$PY" - "$WORK" <<'PY' && pass "thread counts reported; 1 and 2 threads agree to the stated digits; --deterministic bits independent of --threads" || fail "threads"
import json, sys
w = sys.argv[1]
c = {k: json.load(open(f"{w}/{k}.out"))["components"][0] for k in ("t1", "t2", "d1", "d2", "env1")}
s = {k: v["solver"] for k, v in c.items()}
assert s["t1"]["threads"] == 1 and s["t2"]["threads"] == 2, s
assert s["t1"]["blas_threads"] == 1 and s["t2"]["blas_threads"] == 2, s
assert s["d2"]["threads"] == 2 and s["d2"]["blas_threads"] == 1 and s["d2"]["deterministic"] is True, s["d2"]
assert s["t2"]["deterministic"] is False
assert s["env1"]["threads"] == 1, s["env1"]
def omega(d):
    return [complex(float(r), float(i)) for rr, ii in zip(d["period_matrix"]["re"], d["period_matrix"]["im"]) for r, i in zip(rr, ii)]
a, b = omega(c["t1"]), omega(c["t2"])
digits = min(c["t1"]["error_estimate"]["correct_digits"], c["t2"]["error_estimate"]["correct_digits"])
scale = max(abs(z) for z in a)
assert digits >= 8, digits
assert max(abs(x - y) for x, y in zip(a, b)) <= 10.0 ** (-digits) * scale, (digits, a, b)
# pinned: bit for bit, whatever the thread count
assert c["d1"]["period_matrix"] == c["d2"]["period_matrix"], (c["d1"]["period_matrix"], c["d2"]["period_matrix"])
assert c["d1"]["methods"] == c["d2"]["methods"]
PY
# Several components run in parallel, one thread each: the same bits for --threads 1 and 2.
"$PY" - "$WORK/g2.off" "$WORK/two.off" <<'PY'
import sys
src = open(sys.argv[1]).read().split()
assert src[0] == "OFF"
nv, nf = int(src[1]), int(src[2])
verts = [src[4 + 3 * i: 7 + 3 * i] for i in range(nv)]
faces = []
k = 4 + 3 * nv
for _ in range(nf):
    n = int(src[k]); faces.append([int(x) for x in src[k + 1: k + 1 + n]]); k += 1 + n
with open(sys.argv[2], "w") as out:
    out.write(f"OFF\n{2 * nv} {2 * nf} 0\n")
    for shift in (0.0, 10.0):
        for x, y, z in verts:
            out.write(f"{float(x) + shift!r} {y} {z}\n")
    for off in (0, nv):
        for f in faces:
            out.write("3 " + " ".join(str(v + off) for v in f) + "\n")
PY
for t in 1 2; do
  run "two$t" period "$WORK/two.off" --json --quiet --threads "$t"
  expect_status "two$t" 0 || finish
done
"$PY" - "$WORK/two1.out" "$WORK/two2.out" <<'PY' && pass "two components in parallel: same bits for --threads 1 and 2" || fail "components in parallel"
import json, sys
a, b = (json.load(open(p))["components"] for p in sys.argv[1:])
assert len(a) == len(b) == 2
for x, y in zip(a, b):
    assert x["period_matrix"] == y["period_matrix"] and x["methods"] == y["methods"]
    assert y["solver"]["threads"] == 1 and y["solver"]["blas_threads"] == 1
# a translated copy is the same surface: the same Omega up to rounding
for part in ("re", "im"):
    for r0, r1 in zip(a[0]["period_matrix"][part], a[1]["period_matrix"][part]):
        for u, v in zip(r0, r1):
            assert abs(float(u) - float(v)) < 1e-9
PY
finish
