# Every test title that proofs/*.md names exists in tests/ (tests/cli/proof_titles.py), and the
# check itself fails on a proof that names a test that does not exist.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"
ROOT="$(cd "$CLI_DIR/../.." && pwd)"

if ! "$PY" "$CLI_DIR/proof_titles.py" "$ROOT"; then
  fail "proofs/ names tests that do not exist"
fi
# Negative control: a copy of proofs/ that names a missing test must be rejected.
mkdir -p "$WORK/proofs"
cp "$ROOT/proofs/"*.md "$WORK/proofs/"
echo 'Tests: "no test has this title: 7f3c".' >> "$WORK/proofs/README.md"
if "$PY" "$CLI_DIR/proof_titles.py" "$ROOT" "$WORK/proofs" > "$WORK/neg.out"; then
  fail "proof_titles.py accepted a proof naming a missing test"
fi
grep -q '7f3c' "$WORK/neg.out" || fail "proof_titles.py did not name the missing title"
finish
