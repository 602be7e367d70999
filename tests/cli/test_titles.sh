# Every doctest title can be selected by ctest: doctest_discover_tests splits the list of titles at
# ';' (a CMake list), so a title containing ';' becomes filters that match nothing and its test
# "passes" without running. Titles must not contain ';' (commas are escaped and fine).
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"
ROOT="$(cd "$CLI_DIR/../.." && pwd)"

check() {  # check ROOT: prints the offending titles, exit 1 if any
  "$PY" - "$1" <<'PYEOF'
import sys
sys.path.insert(0, sys.argv[1] + "/tests/cli")
from proof_titles import test_titles
bad = [t for t in test_titles(sys.argv[1]) if ";" in t]
for t in bad:
    print("title with ';' (never run by ctest):", t)
print(len(bad), "bad titles")
sys.exit(1 if bad else 0)
PYEOF
}
check "$ROOT" || fail "test titles with ';' are not run by ctest"
# Negative control: a tree with such a title is rejected and the title named.
mkdir -p "$WORK/tests/x" "$WORK/tests/cli"
cp "$CLI_DIR/proof_titles.py" "$WORK/tests/cli/"
echo 'TEST_CASE("a; b") {}' > "$WORK/tests/x/t.cpp"
if check "$WORK" > "$WORK/neg.out"; then
  fail "the check accepted a title with ';'"
fi
grep -q 'a; b' "$WORK/neg.out" || fail "the check did not name the title"
finish
