# Determinism: two runs of `period --json` (and of `topology --json`) give byte-identical output
# apart from the lines inside the "timings" objects (which are removed, together with nothing else).
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run gen generate genus --genus 3 --resolution 5 -o "$WORK/g3.off"
expect_status gen 0 || finish
for k in 1 2; do
  run "p$k" period "$WORK/g3.off" --json --quiet
  run "t$k" topology "$WORK/g3.off" --json
  run "d$k" --json
done
# cut FILE: the JSON text without the lines strictly inside a "timings": { ... } object.
cut_timings() {
  awk 'depth > 0 { depth += gsub(/\{/, "{") - gsub(/\}/, "}"); if (depth > 0) next }
       /"timings": \{/ { depth = 1 } { print }' "$1"
}
for pair in p t d; do
  if cut_timings "$WORK/${pair}1.out" >"$WORK/${pair}1.cut" && cut_timings "$WORK/${pair}2.out" >"$WORK/${pair}2.cut" &&
     cmp -s "$WORK/${pair}1.cut" "$WORK/${pair}2.cut"; then
    pass "$pair: byte-identical apart from timing lines"
  else
    fail "$pair: runs differ: $(diff "$WORK/${pair}1.cut" "$WORK/${pair}2.cut" | head -20)"
  fi
  s1="$("$PY" "$CLI_DIR/pmcheck.py" strip "$WORK/${pair}1.out")" && s2="$("$PY" "$CLI_DIR/pmcheck.py" strip "$WORK/${pair}2.out")" \
    && [ "$s1" = "$s2" ] && pass "$pair: identical JSON without timings" || fail "$pair: JSON without timings differ"
done
# the timing lines are the only ones removed: as many lines as the timings object has members
# (nested "stages" members and its braces included), its closing brace kept
want=$("$PY" -c '
import json, sys
t = json.load(open(sys.argv[1]))["components"][0]["timings"]
print(sum(1 + (len(v) + 1 if isinstance(v, dict) else 0) for v in t.values()))' "$WORK/p1.out")
n1=$(wc -l <"$WORK/p1.out"); n2=$(wc -l <"$WORK/p1.cut")
[ $((n1 - n2)) -eq "$want" ] && pass "exactly the $want timing lines differ at most" || fail "removed $((n1 - n2)) lines, expected $want"
finish
