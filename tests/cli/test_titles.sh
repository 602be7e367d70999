# Every ctest entry of a doctest binary runs its case: tests/main.cpp fails a run whose --test-case
# filter selects nothing (doctest_discover_tests splits titles at ';', and a bogus filter would
# otherwise "pass" with no case run). Checked on test_core, next to the CLI binary.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"
TEST_CORE="$(dirname "$PM")/test_core"
[ -x "$TEST_CORE" ] || skip "test_core not built next to $PM"

title="$("$TEST_CORE" --list-test-cases 2>/dev/null | sed -n 's/^\[doctest\] //;t;p' | grep -v '^=\+$' | grep -m1 .)"
[ -n "$title" ] || fail "test_core lists no test case"
"$TEST_CORE" "--test-case=${title//,/\\,}" > "$WORK/one.out" 2>&1 || fail "the listed title '$title' does not run"
grep -q "test cases: *1 | *1 passed" "$WORK/one.out" || fail "the listed title '$title' did not run exactly one case"
if "$TEST_CORE" "--test-case=no such title 7f3c" > "$WORK/none.out" 2>&1; then
  fail "a --test-case filter that selects nothing passed"
fi
grep -q "no test case matches" "$WORK/none.out" || fail "the empty filter was not named"
finish
