# Progress and timings (issue 9, goal 5): a run that has taken longer than the threshold prints one
# stderr line per stage, from reading the file on, in pipeline order, each with its own duration;
# --quiet silences it; a short run under the default 2 s threshold prints none; the JSON timings
# list the same stages, loading included, and wall_s = load_s + analyze_s covers them.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run gen generate genus --genus 2 --resolution 6 -o "$WORK/g2.off"
expect_status gen 0 || finish

# Threshold 0: every stage is reported.
PERIODMATRIX_PROGRESS_AFTER=0 run loud period "$WORK/g2.off" --json
if expect_status loud 0; then
  "$PY" - "$WORK/loud.err" "$WORK/loud.out" <<'PY' && pass "one progress line per stage, in order, and the same stages in the JSON" || fail "progress lines"
import json, re, sys
lines = open(sys.argv[1]).read().splitlines()
stages = []
for l in lines:
    m = re.fullmatch(r"periodmatrix: (\w+) (\d+\.\d\d) s \(at (\d+\.\d) s\)", l)
    assert m, "unexpected stderr line: " + l
    stages.append(m.group(1))
want = ["read", "validate", "homology", "basis", "geometry", "factor", "solves", "condition", "periods", "error_estimate"]
assert stages == want, stages
t = json.load(open(sys.argv[2]))["components"][0]["timings"]
assert list(t["stages"].keys()) == want, t["stages"].keys()
total = sum(float(v) for v in t["stages"].values())
load = float(t["stages"]["read"]) + float(t["stages"]["validate"])
assert abs(float(t["load_s"]) - load) <= 2e-3 * max(1.0, load) + 2e-6, (t["load_s"], load)
wall = float(t["wall_s"])
assert abs(wall - float(t["load_s"]) - float(t["analyze_s"])) <= 1e-3 * wall + 2e-6
# the stages account for the whole run (bookkeeping between stages is tiny)
assert total <= wall * 1.01 + 1e-4 and total >= 0.8 * wall, (total, wall)
PY
fi

# --quiet: nothing on stderr, same answer.
PERIODMATRIX_PROGRESS_AFTER=0 run quiet period "$WORK/g2.off" --json --quiet
if expect_status quiet 0; then
  [ ! -s "$WORK/quiet.err" ] && pass "--quiet prints no progress" || fail "--quiet printed: $(head -c 300 "$WORK/quiet.err")"
  "$PY" - "$WORK/loud.out" "$WORK/quiet.out" <<'PY' && pass "progress does not change the result" || fail "progress changed the result"
import json, sys
a, b = (json.load(open(p))["components"][0]["period_matrix"] for p in sys.argv[1:])
assert a == b
PY
fi

# Default threshold (2 s): a sub-second run prints nothing.
run short period "$WORK/g2.off" --json
if expect_status short 0; then
  [ ! -s "$WORK/short.err" ] && pass "a short run prints no progress" || fail "short run printed: $(head -c 300 "$WORK/short.err")"
fi

# topology reports its loading stages too.
PERIODMATRIX_PROGRESS_AFTER=0 run topo topology "$WORK/g2.off" --json
if expect_status topo 0; then
  grep -q '^periodmatrix: read ' "$WORK/topo.err" && grep -q '^periodmatrix: validate ' "$WORK/topo.err" \
    && pass "topology reports read and validate" || fail "topology progress: $(head -c 300 "$WORK/topo.err")"
fi
finish
