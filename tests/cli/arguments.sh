# The one argument parser (apps/cmd_args.cpp) behind every subcommand: an unknown option, an option
# without its value and a malformed number are usage errors naming the option, for each command; a
# negative number is a value, not an option; an integral decimal ("8.0") is the integer it spells.
CLI_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$CLI_DIR/common.bash"

USAGE=$(code_of usage)
run gen generate torus --n 8 --m 4 -o "$WORK/t.off"
expect_status gen 0 || finish
T="$WORK/t.off"

# check NAME WANT_STATUS WANT_STDERR_SUBSTRING ARGS...
check() {
  local name="$1" want="$2" text="$3"
  shift 3
  run "$name" "$@"
  if expect_status "$name" "$want" && grep -qF -- "$text" "$WORK/$name.err"; then
    pass "$name: $*"
  else
    fail "$name: $* (status $RC, stderr: $(head -c 300 "$WORK/$name.err"))"
  fi
}

i=0
for cmd in "period $T" "topology $T" "validate $T" "compare $T $T" "generate torus -o $WORK/g.off" \
           "generate torus --levels 2 -o $WORK/fam" "extrapolate $T" "reference --check" "study $T --out $WORK/s" ""; do
  i=$((i + 1))
  # shellcheck disable=SC2086
  check "unknown$i" "$USAGE" "unknown option [--bogus]" $cmd --bogus
  check "unknown_valued$i" "$USAGE" "unknown option [--bogus]" $cmd --bogus 1
done
check novalue1 "$USAGE" "option needs a value [--precision]" period "$T" --precision
check novalue2 "$USAGE" "option needs a value [--orders]" extrapolate "$T" --orders
check novalue3 "$USAGE" "option needs a value [--tol]" compare "$T" "$T" --tol
check badint1 "$USAGE" "option needs an integer [--threads 2.5]" period "$T" --threads 2.5
check badint2 "$USAGE" "option needs an integer [--threads 1e10]" period "$T" --threads 1e10
check badint3 "$USAGE" "option needs an integer [--levels x]" study "$T" --levels x --out "$WORK/s"
check badint4 "$USAGE" "option needs an integer [--n x]" generate torus --n x -o "$WORK/g.off"
check badnum1 "$USAGE" "option needs a number [--weld-tolerance zz]" validate "$T" --weld-tolerance zz
check badnum2 "$USAGE" "option needs a number [--R abc]" generate torus --R abc -o "$WORK/g.off"
check badlist "$USAGE" "option needs comma-separated numbers [--orders a,b]" extrapolate "$T" --orders a,b
check punch "$USAGE" "--punch needs vertex indices" period "$T" --punch 1.5 --punch-radius 0.3

# An integral decimal is the integer it spells: the same mesh, byte for byte.
run n8 generate torus --n 8 --m 4 -o "$WORK/a.off"
run n8d generate torus --n 8.0 --m 4e0 -o "$WORK/b.off"
expect_status n8 0 && expect_status n8d 0 && cmp -s "$WORK/a.off" "$WORK/b.off" \
  && pass "--n 8.0 --m 4e0 writes the mesh of --n 8 --m 4" || fail "integral decimals differ from integers"
# A negative number is an option's value (and a positional argument is not an option).
run neg generate flat-torus --tau-re -0.3 --tau-im 1.2 --n 3 --m 3 -o "$WORK/neg.pmi"
run negp period "$WORK/neg.pmi" --json --quiet --no-error-estimate
if expect_status neg 0 && expect_status negp 0 && "$PY" - "$WORK/negp.out" <<'PYEOF'
import json, sys
c = json.load(open(sys.argv[1]))["components"][0]["period_matrix"]
# The flat torus's period is its tau (proofs/flat-torus.md), up to tau -> tau + n: re = -0.3 mod 1.
re, im = float(c["re"][0][0]), float(c["im"][0][0])
assert abs((re + 0.3) - round(re + 0.3)) < 1e-12 and abs(im - 1.2) < 1e-12, c
PYEOF
then pass "--tau-re -0.3: a negative value, Omega = tau"; else fail "--tau-re -0.3"; fi
finish
