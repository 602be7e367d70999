# Determinism: two runs of `period --json` (and of `topology --json`) give byte-identical output
# apart from the "timings" members (which are removed, together with nothing else).
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

run gen generate genus --genus 3 --resolution 5 -o "$WORK/g3.off"
expect_status gen 0 || finish
for k in 1 2; do
  run "p$k" period "$WORK/g3.off" --json --quiet
  run "t$k" topology "$WORK/g3.off" --json
  run "d$k" --json
done
for pair in p t d; do
  if grep -v -E '"(topology|geometry|harmonic|periods|total)_s"' "$WORK/${pair}1.out" >"$WORK/${pair}1.cut" &&
     grep -v -E '"(topology|geometry|harmonic|periods|total)_s"' "$WORK/${pair}2.out" >"$WORK/${pair}2.cut" &&
     cmp -s "$WORK/${pair}1.cut" "$WORK/${pair}2.cut"; then
    pass "$pair: byte-identical apart from timing lines"
  else
    fail "$pair: runs differ: $(diff "$WORK/${pair}1.cut" "$WORK/${pair}2.cut" | head -20)"
  fi
  s1="$("$PY" "$CLI_DIR/pmcheck.py" strip "$WORK/${pair}1.out")" && s2="$("$PY" "$CLI_DIR/pmcheck.py" strip "$WORK/${pair}2.out")" \
    && [ "$s1" = "$s2" ] && pass "$pair: identical JSON without timings" || fail "$pair: JSON without timings differ"
done
# the timing lines are the only ones removed: the stripped text has as many lines as the JSON
# minus the timings object (5 members)
n1=$(wc -l <"$WORK/p1.out"); n2=$(wc -l <"$WORK/p1.cut")
[ $((n1 - n2)) -eq 5 ] && pass "exactly the 5 timing members differ at most" || fail "removed $((n1 - n2)) lines, expected 5"
finish
