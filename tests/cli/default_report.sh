# `periodmatrix` with no arguments: exit 0 and a 2x2 period matrix report of the built-in genus-2
# surface; `periodmatrix --json` is the same surface as a schema-valid JSON result of genus 2, and
# the report prints the numbers of the JSON (rounded to 8 decimals).
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run noargs
if expect_status noargs 0; then
  pycheck "report shows a 2x2 energy Omega (Re and Im blocks) and genus 2" "$WORK/noargs.out" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
assert "genus 2" in text, "no 'genus 2' in the report:\n" + text[:2000]
i = text.find("Omega (energy")
assert i >= 0, "no 'Omega (energy' block:\n" + text[:2000]
lines = text[i:].splitlines()[1:5]
num = r"-?\d+\.\d+"
for k, label in enumerate(("Re = ", "Re = ", "Im = ", "Im = ")):
    line = lines[k]
    if k % 2 == 0:
        assert label in line, "expected %r in %r" % (label, line)
    cells = re.findall(num, line.split("[", 1)[1])
    assert len(cells) == 2, "row %r should hold 2 numbers" % line
PY
fi

run json --json
if expect_status json 0; then
  if ! "$PY" "$CLI_DIR/pmcheck.py" schema "$WORK/json.out" 2; then fail "default --json schema"; else pass "default --json schema"; fi
  pycheck "the report's numbers are the JSON's energy Omega rounded to 8 decimals" "$WORK/noargs.out" "$WORK/json.out" <<'PY'
import json, re, sys
text = open(sys.argv[1]).read()
c = json.load(open(sys.argv[2]))["components"][0]
i = text.find("Omega (energy")
lines = text[i:].splitlines()[1:5]
shown = [[float(x) for x in re.findall(r"-?\d+\.\d+", l.split("[", 1)[1])] for l in lines]
want = [[float(x) for x in row] for row in c["methods"]["energy"]["period_matrix"]["re"]] + \
       [[float(x) for x in row] for row in c["methods"]["energy"]["period_matrix"]["im"]]
for s, w in zip(shown, want):
    for a, b in zip(s, w):
        assert abs(a - b) <= 0.6e-8, "report %r vs JSON %r" % (s, w)
PY
fi

run help --help
expect_status help 0 && grep -q "usage:" "$WORK/help.out" && pass "--help prints usage" || fail "--help prints usage"

run badcmd frobnicate
expect_status badcmd "$(code_of usage)" && pass "unknown command: usage status"
finish
