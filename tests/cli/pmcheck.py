"""Checks on the JSON written by `periodmatrix ... --json` (standard library only).

Used by the CLI tests (tests/cli/*.sh) as `python3 pmcheck.py COMMAND ARGS...`; exits non-zero with
a message on the first violated check. Commands:
  schema FILE [GENUS]           the documented schema of a period result, for every component, and
                                the mathematics it must satisfy (see check_period_component)
  tau FILE RE IM TOL METHOD...  genus 1: |tau - (RE + i IM)| <= TOL for each METHOD
  taured FILE RE IM TOL METHOD... the same after SL(2, Z)-reducing both sides
  cycles FILE OUT               writes component 0's cycles to OUT, one vertex walk per line
  strip FILE                    prints the document without "timings" members (canonical form)
  transvect FILE OUT            writes the cycles of component 0 with a_1 replaced by a_1 + b_1
                                (a symplectic change of basis) to OUT
  swap FILE OUT                 writes the cycles with a_1 and b_1 exchanged (intersection
                                matrix no longer J) to OUT
  covariant A B                 B's energy Omega equals M.Omega_A for M the transvection above
"""
import cmath
import json
import math
import sys


def fail(msg):
    raise SystemExit("check failed: " + msg)


def load(path):
    with open(path) as f:
        return json.load(f)


def number(text, where):
    if not isinstance(text, str):
        fail("%s: matrix entries must be decimal strings, got %r" % (where, text))
    try:
        x = float(text)
    except ValueError:
        fail("%s: not a decimal number: %r" % (where, text))
    if not math.isfinite(x):
        fail("%s: not finite: %r" % (where, text))
    return x


def matrix(m, g, where):
    if not isinstance(m, list) or len(m) != g or any(not isinstance(r, list) or len(r) != g for r in m):
        fail("%s: not a %dx%d matrix: %r" % (where, g, g, m))
    return [[number(x, "%s[%d][%d]" % (where, i, k)) for k, x in enumerate(r)] for i, r in enumerate(m)]


def omega(pm, g, where):
    for key in ("re", "im"):
        if key not in pm:
            fail("%s: missing %r" % (where, key))
    re = matrix(pm["re"], g, where + ".re")
    im = matrix(pm["im"], g, where + ".im")
    return [[complex(re[i][k], im[i][k]) for k in range(g)] for i in range(g)]


def cholesky_positive(a):
    """True when the symmetric matrix a (list of lists) is positive definite (Cholesky succeeds)."""
    n = len(a)
    low = [[0.0] * n for _ in range(n)]
    for i in range(n):
        for k in range(i + 1):
            s = a[i][k] - sum(low[i][t] * low[k][t] for t in range(k))
            if i == k:
                if s <= 0:
                    return False
                low[i][i] = math.sqrt(s)
            else:
                low[i][k] = s / low[k][k]
    return True


def symplectic_j(g):
    return [[(1 if k == i + g else -1 if i == k + g else 0) for k in range(2 * g)] for i in range(2 * g)]


def require(d, key, where):
    if key not in d:
        fail("%s: missing member %r" % (where, key))
    return d[key]


def check_topology_fields(c, where):
    for key in ("vertices", "edges", "faces", "euler_characteristic", "orientable", "genus",
                "boundary_loops", "boundary", "betti", "torsion", "cycles", "intersection_matrix"):
        require(c, key, where)
    V, E, F = c["vertices"], c["edges"], c["faces"]
    if V - E + F != c["euler_characteristic"]:
        fail("%s: V - E + F = %d but euler_characteristic = %r" % (where, V - E + F, c["euler_characteristic"]))
    if len(c["betti"]) != 3 or len(c["torsion"]) != 3:
        fail("%s: betti and torsion need 3 entries: %r %r" % (where, c["betti"], c["torsion"]))
    b = c["betti"]
    if b[0] - b[1] + b[2] != c["euler_characteristic"]:
        fail("%s: alternating sum of betti %r != chi %r" % (where, b, c["euler_characteristic"]))
    if len(c["boundary"]) != c["boundary_loops"]:
        fail("%s: %d boundary lists for boundary_loops = %r" % (where, len(c["boundary"]), c["boundary_loops"]))


def check_period_component(c, want_genus, where):
    """Schema and mathematics of one closed/open orientable component of a `period --json` run."""
    check_topology_fields(c, where)
    if c["orientable"] is not True:
        fail("%s: orientable should be true" % where)
    chi, nb = c["euler_characteristic"], c["boundary_loops"]
    g_in = (2 - chi - nb) // 2
    if c["genus"] != g_in:
        fail("%s: genus %r but (2 - chi - b)/2 = %d" % (where, c["genus"], g_in))
    if want_genus is not None and c["genus"] != want_genus:
        fail("%s: genus %r, expected %d" % (where, c["genus"], want_genus))
    if nb == 0:
        if c["betti"] != [1, 2 * g_in, 1] or c["torsion"] != [[], [], []]:
            fail("%s: homology of a closed genus-%d surface should be betti [1, %d, 1], no torsion: %r %r"
                 % (where, g_in, 2 * g_in, c["betti"], c["torsion"]))
        g = g_in
    else:
        g = require(c, "double_genus", where)
    cycles = c["cycles"]
    if len(cycles) != 2 * g:
        fail("%s: %d cycles for genus %d" % (where, len(cycles), g))
    for i, cyc in enumerate(cycles):
        if len(cyc) < 2 or cyc[0] != cyc[-1]:
            fail("%s: cycle %d is not a closed vertex list (first vertex repeated at the end)" % (where, i))
    if c["intersection_matrix"] != symplectic_j(g):
        fail("%s: intersection matrix %r is not J" % (where, c["intersection_matrix"]))
    top = omega(require(c, "period_matrix", where), g, where + ".period_matrix")
    methods = require(c, "methods", where)
    for name in ("energy", "gwy"):
        m = require(methods, name, where + ".methods")
        require(m, "diagnostics", where + ".methods." + name)
        omega(require(m, "period_matrix", where + ".methods." + name), g, where + ".methods." + name)
    if methods["energy"]["period_matrix"] != c["period_matrix"]:
        fail("%s: period_matrix is not the energy method's" % where)
    bounds = require(c, "bounds", where)
    for key in ("im_lower", "im_upper", "width"):
        require(bounds, key, where + ".bounds")
    if g == 0:
        return
    matrix(bounds["im_lower"], g, where + ".bounds.im_lower")
    matrix(bounds["im_upper"], g, where + ".bounds.im_upper")
    # energy Omega: symmetric (relative 1e-10) with positive definite imaginary part
    scale = max(abs(z) for row in top for z in row)
    asym = max(abs(top[i][k] - top[k][i]) for i in range(g) for k in range(g))
    if not asym <= 1e-10 * scale:
        fail("%s: energy Omega not symmetric: max |Omega - Omega^T| = %g (scale %g)" % (where, asym, scale))
    im = [[(top[i][k].imag + top[k][i].imag) / 2 for k in range(g)] for i in range(g)]
    if not cholesky_positive(im):
        fail("%s: Im Omega (energy) is not positive definite: %r" % (where, im))
    d = methods["energy"]["diagnostics"]
    if number(require(d, "lambda_min_im", where), where + ".lambda_min_im") <= 0:
        fail("%s: energy lambda_min_im <= 0" % where)
    gd = methods["gwy"]["diagnostics"]
    number(require(gd, "symmetry_defect", where + ".methods.gwy.diagnostics"), where + ".gwy.symmetry_defect")


def cmd_schema(path, genus=None):
    doc = load(path)
    if not isinstance(require(doc, "schema", "document"), str) or not doc["schema"]:
        fail("schema must be a non-empty string")
    comps = require(doc, "components", "document")
    if not isinstance(comps, list) or not comps:
        fail("components must be a non-empty array")
    for i, c in enumerate(comps):
        check_period_component(c, None if genus is None else int(genus), "components[%d]" % i)


def tau_of(c, method):
    o = omega(c["methods"][method]["period_matrix"], 1, method)
    return o[0][0]


def cmd_tau(path, re, im, tol, *methods):
    c = load(path)["components"][0]
    want = complex(float(re), float(im))
    for m in methods:
        t = tau_of(c, m)
        if not abs(t - want) <= float(tol):
            fail("%s: tau = %r, expected %r within %s (|diff| = %g)" % (m, t, want, tol, abs(t - want)))
        print("%s: tau = %.17g + %.17gi, |diff| = %.3g" % (m, t.real, t.imag, abs(t - want)))


def reduce_tau(t):
    """The SL(2, Z)-reduced modulus: |Re| <= 1/2, |tau| >= 1 (the standard algorithm)."""
    for _ in range(1000):
        t -= round(t.real)
        if abs(t) < 1 - 1e-15:
            t = -1 / t
        else:
            return t
    fail("no reduction of %r" % t)


def cmd_taured(path, re, im, tol, *methods):
    """Like tau, but both sides SL(2, Z)-reduced: the basis the program chose does not matter."""
    c = load(path)["components"][0]
    want = reduce_tau(complex(float(re), float(im)))
    for m in methods:
        raw = tau_of(c, m)
        t = reduce_tau(raw)
        if not abs(t - want) <= float(tol):
            fail("%s: reduced tau = %r (raw %r), expected %r within %s (|diff| = %g)" % (m, t, raw, want, tol, abs(t - want)))
        print("%s: tau = %.17g + %.17gi, reduced %.17g + %.17gi, |diff| = %.3g" % (m, raw.real, raw.imag, t.real, t.imag, abs(t - want)))


def write_cycles(cycles, out):
    with open(out, "w") as f:
        f.write("# cycles, one closed vertex walk per line\n")
        for cyc in cycles:
            f.write(" ".join(str(v) for v in cyc) + "\n")


def cmd_cycles(path, out):
    write_cycles(load(path)["components"][0]["cycles"], out)


def concatenate(p, q):
    """The closed walk p then q (vertex lists, first vertex repeated) joined at a shared vertex."""
    common = sorted(set(p[:-1]) & set(q[:-1]))
    if not common:
        fail("cycles share no vertex")
    v = common[0]
    i, k = p.index(v), q.index(v)
    pp = p[i:-1] + p[:i]
    qq = q[k:-1] + q[:k]
    return pp + qq + [v]


def cmd_transvect(path, out):
    cycles = load(path)["components"][0]["cycles"]
    g = len(cycles) // 2
    cycles = list(cycles)
    cycles[0] = concatenate(cycles[0], cycles[g])
    write_cycles(cycles, out)


def cmd_swap(path, out):
    cycles = list(load(path)["components"][0]["cycles"])
    g = len(cycles) // 2
    cycles[0], cycles[g] = cycles[g], cycles[0]
    write_cycles(cycles, out)


def solve(a, b):
    """Solves a x = b (complex, Gaussian elimination with partial pivoting); b is a matrix."""
    n = len(a)
    m = [list(a[i]) + list(b[i]) for i in range(n)]
    for col in range(n):
        piv = max(range(col, n), key=lambda r: abs(m[r][col]))
        m[col], m[piv] = m[piv], m[col]
        for r in range(n):
            if r != col:
                f = m[r][col] / m[col][col]
                m[r] = [x - f * y for x, y in zip(m[r], m[col])]
    return [[m[i][n + k] / m[i][i] for k in range(len(b[0]))] for i in range(n)]


def cmd_covariant(path_a, path_b):
    """a'_1 = a_1 + b_1, other cycles unchanged: M = [[I, E11], [0, I]], M.Omega = Omega (I + E11 Omega)^-1."""
    ca, cb = load(path_a)["components"][0], load(path_b)["components"][0]
    g = len(ca["cycles"]) // 2
    oa = omega(ca["methods"]["energy"]["period_matrix"], g, "A")
    ob = omega(cb["methods"]["energy"]["period_matrix"], g, "B")
    den = [[(1 if i == k else 0) + (oa[0][k] if i == 0 else 0) for k in range(g)] for i in range(g)]
    # X = Omega den^-1  <=>  den^T X^T = Omega^T
    dent = [[den[k][i] for k in range(g)] for i in range(g)]
    oat = [[oa[k][i] for k in range(g)] for i in range(g)]
    xt = solve(dent, oat)
    x = [[xt[k][i] for k in range(g)] for i in range(g)]
    scale = max(abs(z) for row in ob for z in row)
    err = max(abs(x[i][k] - ob[i][k]) for i in range(g) for k in range(g))
    if not err <= 1e-10 * scale:
        fail("M.Omega_A differs from Omega_B by %g (scale %g)" % (err, scale))
    print("max |M.Omega_A - Omega_B| = %.3g" % err)


def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k != "timings"}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v


def cmd_strip(path):
    print(json.dumps(strip(load(path)), sort_keys=True, indent=1))


if __name__ == "__main__":
    cmds = {"schema": cmd_schema, "tau": cmd_tau, "cycles": cmd_cycles, "strip": cmd_strip,
            "transvect": cmd_transvect, "taured": cmd_taured, "swap": cmd_swap, "covariant": cmd_covariant}
    if len(sys.argv) < 2 or sys.argv[1] not in cmds:
        raise SystemExit(__doc__)
    cmds[sys.argv[1]](*sys.argv[2:])
