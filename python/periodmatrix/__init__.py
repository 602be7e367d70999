"""periodmatrix: period matrices of triangle meshes (Gu, Wang and Yau 2004), from Python.

    >>> import periodmatrix
    >>> [a] = periodmatrix.analyze(periodmatrix.generate("flat-torus", tau_re="1/2", tau_im=1))
    >>> a.genus, a.omega            # doctest: +SKIP
    (1, array([[0.5+1.j]]))

Every function takes a mesh: a path (str or os.PathLike; OFF, OBJ, PLY, STL, PMI and, with meshio,
any format meshio reads), a tuple (V, F) of numpy arrays (V float (n, 3), F integer (m, 3),
0-based), a meshio.Mesh with "triangle" cells, any object with .vertices and .faces (trimesh),
or an IntrinsicMesh. Results follow the CLI's JSON schema (README.md, "Reading the output") and
conventions (proofs/conventions.md): a_i . b_j = delta_ij, Omega_ij = int_{b_i} phi_j with
int_{a_i} phi_j = delta_ij. Errors are periodmatrix.Error (a ValueError) with .code,
.exit_status and .element; wrong argument types are TypeError. The GIL is released while the
library computes, so threads analyse in parallel.
"""

import json as _json
import math as _math
import numbers as _numbers
import os as _os
from fractions import Fraction as _Fraction

import numpy as _np

from . import _core
from ._errors import Error, InputTypeError, make_error as _make_error, type_error as _type_error
from ._errors import usage_error as _usage_error

__all__ = [
    "Analysis", "Comparison", "Error", "IntrinsicMesh", "Topology", "analyze", "batch", "compare",
    "generate", "identify", "period_matrix", "siegel_reduce", "topology",
]


# ---- intrinsic meshes ---------------------------------------------------------------------------

def _decimal(x):
    """Shortest decimal text that reads back as the double x (no exponent)."""
    return _np.format_float_positional(float(x), unique=True, trim="-")


class IntrinsicMesh:
    """A Delta-complex with a length per edge: a surface known by its metric only.

    ``IntrinsicMesh(faces, lengths)``: ``faces`` is an (m, 3) integer array of vertex triples
    (counter-clockwise, 0-based), ``lengths`` one positive length per edge. **Edge numbering:**
    the edges are the vertex pairs {faces[f, i], faces[f, (i+1) % 3]} in order of first
    appearance, scanning f = 0, 1, ..., m-1 and i = 0, 1, 2 (side i runs from corner i to corner
    i+1); ``IntrinsicMesh.number_edges(faces)`` returns that numbering as ``(edges, face_edges)``.
    A general Delta-complex (loops, several edges between two vertices, as on a one-vertex
    torus) passes ``face_edges`` too: an (m, 3) array whose entry [f, i] is the edge of side i of
    face f, ``k`` when the side runs along edge k's orientation and ``~k`` (= -k-1) against it;
    edge k is oriented as the first side that names it. ``squared_lengths=`` may replace
    ``lengths``. Validation is the .pmi reader's (docs/intrinsic-format.md): strict triangle
    inequalities, manifold edges and vertices, orientability.

    Attributes: faces, face_edges, edges ((k, 2) tail, head), lengths, squared_lengths,
    num_vertices.
    """

    def __init__(self, faces, lengths=None, *, squared_lengths=None, face_edges=None):
        faces = _np.asarray(faces)
        if faces.dtype.kind not in "iu":
            raise _type_error(f"faces must have an integer dtype, not {faces.dtype}")
        if faces.ndim != 2 or faces.shape[1] != 3:
            raise _type_error(f"faces must have shape (m, 3), not {faces.shape}")
        if faces.shape[0] == 0:
            raise _make_error("empty_file", 10, "the intrinsic mesh has no faces")
        faces = _np.array(faces, dtype=_np.int64)
        if faces.min() < 0:
            f = int(_np.argmax((faces < 0).any(axis=1)))
            raise _make_error("index_out_of_range", 13, "negative vertex index", f"face {f}")
        if face_edges is None:
            edges, face_edges = self.number_edges(faces)
        else:
            face_edges = _np.asarray(face_edges)
            if face_edges.dtype.kind not in "iu":
                raise _type_error(f"face_edges must have an integer dtype, not {face_edges.dtype}")
            if face_edges.shape != faces.shape:
                raise _type_error(f"face_edges must have the shape of faces {faces.shape}, not {face_edges.shape}")
            face_edges = _np.array(face_edges, dtype=_np.int64)
            edges = self._edges_from_refs(faces, face_edges)
        if (lengths is None) == (squared_lengths is None):
            raise _type_error("give exactly one of lengths and squared_lengths")
        given = lengths if lengths is not None else squared_lengths
        values = _np.asarray(given)
        if values.dtype.kind not in "fiu":
            raise _type_error(f"lengths must be real numbers, not {values.dtype}")
        values = _np.array(values, dtype=_np.float64).reshape(-1) if values.ndim == 1 else values
        if values.ndim != 1 or values.shape[0] != edges.shape[0]:
            raise _type_error(f"expected {edges.shape[0]} edge lengths (see the edge numbering), got shape {values.shape}")
        bad = ~(_np.isfinite(values) & (values > 0))
        if bad.any():
            k = int(_np.argmax(bad))
            raise _make_error("invalid_length", 23, "edge length must be positive and finite", f"edge {k}")
        if lengths is not None:
            self._sq = values * values
            self._sq_text = ["L:" + _decimal(x) for x in values]
        else:
            self._sq = values
            self._sq_text = [_decimal(x) for x in values]
        self.faces, self.face_edges, self.edges = faces, face_edges, edges
        self.num_vertices = int(faces.max()) + 1

    @staticmethod
    def number_edges(faces):
        """(edges (k, 2), face_edges (m, 3)) of the documented numbering of a triangle list."""
        faces = _np.asarray(faces, dtype=_np.int64)
        index, edges = {}, []
        face_edges = _np.empty(faces.shape, dtype=_np.int64)
        for f, (a, b, c) in enumerate(faces.tolist()):
            for i, (u, v) in enumerate(((a, b), (b, c), (c, a))):
                k = index.get((u, v))
                if k is not None:
                    face_edges[f, i] = k
                    continue
                k = index.get((v, u))
                if k is not None:
                    face_edges[f, i] = ~k
                    continue
                k = index[(u, v)] = len(edges)
                edges.append((u, v))
                face_edges[f, i] = k
        return _np.array(edges, dtype=_np.int64).reshape(-1, 2), face_edges

    @staticmethod
    def _edges_from_refs(faces, face_edges):
        k_of = _np.where(face_edges >= 0, face_edges, ~face_edges)
        if k_of.size == 0:
            return _np.zeros((0, 2), dtype=_np.int64)
        n = int(k_of.max()) + 1
        if n > 3 * faces.shape[0]:
            raise _make_error("index_out_of_range", 13, "edge index out of range",
                              f"face {int(_np.argmax((k_of >= 3 * faces.shape[0]).any(axis=1)))}")
        edges = _np.full((n, 2), -1, dtype=_np.int64)
        for f in range(faces.shape[0]):
            for i in range(3):
                k = int(k_of[f, i])
                if edges[k, 0] >= 0:
                    continue
                u, v = int(faces[f, i]), int(faces[f, (i + 1) % 3])
                edges[k] = (u, v) if face_edges[f, i] >= 0 else (v, u)
        if (edges[:, 0] < 0).any():
            k = int(_np.argmax(edges[:, 0] < 0))
            raise _make_error("bad_token", 12, "edge not used by any face", f"edge {k}")
        return edges

    @property
    def squared_lengths(self):
        return self._sq.copy()

    @property
    def lengths(self):
        return _np.sqrt(self._sq)

    @classmethod
    def _from_parts(cls, parts):
        self = cls.__new__(cls)
        tails = _np.asarray(parts["tails"], dtype=_np.int64)
        heads = _np.asarray(parts["heads"], dtype=_np.int64)
        self.edges = _np.stack([tails, heads], axis=1)
        self.face_edges = _np.asarray(parts["face_edges"], dtype=_np.int64)
        refs = self.face_edges
        k = _np.where(refs >= 0, refs, ~refs)
        self.faces = _np.where(refs >= 0, self.edges[k, 0], self.edges[k, 1])
        self._sq = _np.asarray(parts["squared_lengths"], dtype=_np.float64)
        self._sq_text = list(parts["squared_length_text"])
        self.num_vertices = int(parts["num_vertices"])
        return self

    def _load(self, allow_nonorientable):
        return _core.load_intrinsic(self.num_vertices, self.edges[:, 0].copy(), self.edges[:, 1].copy(),
                                    self._sq, self._sq_text, self.face_edges, allow_nonorientable)

    def __repr__(self):
        return (f"IntrinsicMesh({self.num_vertices} vertices, {self.edges.shape[0]} edges, "
                f"{self.faces.shape[0]} faces)")


# ---- results ------------------------------------------------------------------------------------

class Topology:
    """The topology of one connected component (the CLI's `topology --json` component object)."""

    def __init__(self, core, component):
        self._core = core
        self._component = component
        self._doc = None

    @property
    def _json(self):
        if self._doc is None:
            self._doc = _json.loads(self._core.to_json())
        return self._doc

    component = property(lambda self: self._component, doc="index of the component in the input")
    vertices = property(lambda self: self._json["vertices"])
    edges = property(lambda self: self._json["edges"])
    faces = property(lambda self: self._json["faces"])
    euler_characteristic = property(lambda self: self._json["euler_characteristic"])
    orientable = property(lambda self: self._json["orientable"])
    genus = property(lambda self: self._json["genus"], doc="genus of the input surface (None if non-orientable)")
    boundary_loops = property(lambda self: self._json["boundary_loops"])
    betti = property(lambda self: self._json["betti"])
    torsion = property(lambda self: self._json["torsion"])
    cycles = property(lambda self: self._json.get("cycles", []),
                      doc="a_1..a_g, b_1..b_g as vertex walks (on a doubled surface [vertex, sheet] pairs)")
    notes = property(lambda self: list(self._json.get("notes", [])))

    @property
    def intersection_matrix(self):
        """Exact intersection numbers of the cycles (int64, 2g x 2g; J for the canonical basis)."""
        return self._core.intersection_matrix

    def to_json(self):
        """This component's JSON object, exactly as the CLI prints it, as a str."""
        return self._core.to_json()

    def __repr__(self):
        return f"<periodmatrix.{type(self).__name__} component {self._component}, genus {self.genus}>"


class Analysis(Topology):
    """Everything computed for one connected component (the CLI's `period --json` component)."""

    @property
    def omega(self):
        """The default method's period matrix, complex128 g x g (0 x 0 for genus 0)."""
        return self._core.omega()

    @property
    def methods(self):
        """dict method name ("energy", "gwy", "gwy_reading2") -> complex128 g x g."""
        return {name: self._core.method_omega(name) for name in self._core.method_names()}

    @property
    def omega_decimal(self):
        """{"re": [[str]], "im": [[str]]}: every digit of the working precision (the JSON's)."""
        re, im = self._core.decimal()
        return {"re": re, "im": im}

    @property
    def precision_bits(self):
        """Binary digits of the working precision (53 for double)."""
        return self._core.working()[0]

    def omega_mpmath(self):
        """The period matrix as an mpmath matrix whose entries are the working-precision values
        exactly (built at max(mpmath.mp.prec, precision_bits) bits)."""
        import mpmath

        bits, re, im = self._core.working()
        with mpmath.workprec(max(bits, mpmath.mp.prec)):
            def entry(r, i):
                return mpmath.mpc(mpmath.mpf((int(r[0]), int(r[1]))), mpmath.mpf((int(i[0]), int(i[1]))))
            g = len(re)
            m = mpmath.matrix(g, g)
            for a in range(g):
                for b in range(g):
                    m[a, b] = entry(re[a][b], im[a][b])
            return m

    @property
    def diagnostics(self):
        """The default method's diagnostics (README, "What it computes" 5), as floats."""
        return self._core.diagnostics()

    @property
    def bounds(self):
        """{"im_lower", "im_upper"}: the Loewner enclosure of Im Omega of the polyhedral surface."""
        lower, upper, width = self._core.bounds()
        return {"im_lower": lower, "im_upper": upper, "width": width}

    @property
    def correct_digits(self):
        """Correct decimal digits of Omega from the residual-based estimate (-1 if none)."""
        return self._core.correct_digits()

    @property
    def precision(self):
        """The working precision as the JSON names it ("double", "256-bit MPFR", ...)."""
        return self._json.get("precision", self._core.precision_name)


class Comparison:
    """Result of compare(): the same fields as `periodmatrix compare --json`."""

    def __init__(self, d):
        self.genus = d["genus"]
        self.equivalent = bool(d["equivalent"])
        self.mirror = bool(d["mirror"])
        self.transform = d["transform"]
        self.distance = float(d["distance"])
        self.distance_is_lower_bound = bool(d["distance_is_lower_bound"])
        self.direct_distance = float(d["direct_distance"])
        self.mirror_distance = float(d["mirror_distance"])
        self._json = d["json"]

    def to_json(self):
        """The CLI's `compare --json` document, as a str."""
        return self._json

    def __bool__(self):
        return self.equivalent

    def __repr__(self):
        return (f"Comparison(equivalent={self.equivalent}, mirror={self.mirror}, distance={self.distance:.3g}"
                f"{' (lower bound)' if self.distance_is_lower_bound else ''})")


# ---- the functions ------------------------------------------------------------------------------

def _options(precision, method, solver, intrinsic_delaunay, double_open, cycles, verify, certify, threads=0):
    if isinstance(precision, bool) or not isinstance(precision, (str, _numbers.Integral)):
        raise TypeError(f"precision must be a str or an int number of bits, not {type(precision).__name__}")
    for name, value in (("method", method), ("solver", solver)):
        if not isinstance(value, str):
            raise TypeError(f"{name} must be a str, not {type(value).__name__}")
    walks = []
    if cycles is not None:
        if isinstance(cycles, (str, bytes)):
            raise TypeError("cycles must be a list of vertex walks (lists of int)")
        for walk in cycles:
            w = _np.asarray(walk)
            if w.ndim != 1 or (w.size and w.dtype.kind not in "iu"):
                raise TypeError("cycles must be a list of vertex walks (lists of int)")
            walks.append([int(v) for v in w.tolist()])
    return _core.make_options(str(precision), method, solver, bool(intrinsic_delaunay), bool(double_open), walks,
                              bool(verify), bool(certify), int(threads))


def _load(mesh, allow_nonorientable, cycles=None):
    from . import _mesh

    surfaces = _mesh.load(mesh, allow_nonorientable)
    if not surfaces:
        raise _make_error("empty_file", 10, "the mesh has no faces")
    if cycles is not None and len(surfaces) != 1:
        raise _usage_error("cycles needs a mesh with one component")
    return surfaces


def analyze(mesh, *, precision="double", method="energy", solver="auto", intrinsic_delaunay=False, double_open=True,
            cycles=None, verify=False, certify=False):
    """The period matrix of every connected component of ``mesh``: a list of Analysis.

    precision: "double", "long-double", "float128", "exact" or an int number of bits (MPFR).
    method: the default method ("energy", "gwy", "gwy_reading2"); all are computed.
    solver: "auto", "direct", "cholmod", "refine", "cg". Open surfaces are doubled unless
    double_open=False (then Error "open_surface"). cycles: your own basis, 2g closed vertex walks
    in the input's numbering (one component only). verify / certify as the CLI's --verify,
    --certify.
    """
    options = _options(precision, method, solver, intrinsic_delaunay, double_open, cycles, verify, certify)
    surfaces = _load(mesh, False, cycles)
    return [Analysis(_core.analyze(s, options), i) for i, s in enumerate(surfaces)]


def period_matrix(mesh, **options):
    """The Analysis of a connected mesh (the options of analyze). A mesh with several components
    raises Error with code "several_components"."""
    opts = _options(options.pop("precision", "double"), options.pop("method", "energy"), options.pop("solver", "auto"),
                    options.pop("intrinsic_delaunay", False), options.pop("double_open", True),
                    options.get("cycles"), options.pop("verify", False), options.pop("certify", False))
    cycles = options.pop("cycles", None)
    if options:
        raise TypeError(f"period_matrix() got an unexpected keyword argument {next(iter(options))!r}")
    surfaces = _load(mesh, False, cycles)
    if len(surfaces) != 1:
        raise _make_error("several_components", 2,
                          f"the mesh has {len(surfaces)} connected components; use analyze() for one result each")
    return Analysis(_core.analyze(surfaces[0], opts), 0)


def topology(mesh, *, cycles=None):
    """The topology of every connected component: a list of Topology (non-orientable surfaces
    included: genus None, their homology with torsion)."""
    options = _options("double", "energy", "auto", False, True, cycles, False, False)
    surfaces = _load(mesh, True, cycles)
    return [Topology(_core.topology(s, options), i) for i, s in enumerate(surfaces)]


def _matrix_text(x, name):
    if isinstance(x, Analysis):
        d = x.omega_decimal
        if not d["re"]:
            raise _usage_error(f"{name} has an empty period matrix (genus 0)")
        return d["re"], d["im"]
    a = _np.asarray(x)
    if a.dtype.kind not in "biufc":
        raise TypeError(f"{name} must be a complex matrix or an Analysis, not {type(x).__name__}")
    if a.ndim != 2 or a.shape[0] != a.shape[1] or a.shape[0] == 0:
        raise TypeError(f"{name} must be a square g x g matrix, not of shape {a.shape}")
    a = a.astype(_np.complex128)
    if not _np.isfinite(a).all():
        raise _usage_error(f"{name} has a non-finite entry")
    return ([[repr(float(v.real)) for v in row] for row in a], [[repr(float(v.imag)) for v in row] for row in a])


def compare(a, b, tol=1e-8):
    """Are two period matrices (numpy g x g, or Analysis) Sp(2g, Z)-equivalent within tol?

    Returns a Comparison with equivalent, mirror (only -conj(a) matches b), transform (int64
    2g x 2g, M . a ~ b), distance (the basis-independent distance of proofs/compare.md), as
    `periodmatrix compare --json`. Analysis inputs are compared through their decimal strings,
    exactly as the CLI compares two JSON results.
    """
    tol = float(tol)
    if not tol > 0 or not _np.isfinite(tol):
        raise _usage_error("tol must be positive and finite", repr(tol))
    re_a, im_a = _matrix_text(a, "a")
    re_b, im_b = _matrix_text(b, "b")
    return Comparison(_core.compare_text(re_a, im_a, re_b, im_b, repr(tol)))


def siegel_reduce(omega):
    """Siegel reduction (proofs/siegel.md): (reduced, transform) with reduced = M . omega,
    M = transform in Sp(2g, Z) (int64 2g x 2g)."""
    a = _np.asarray(omega)
    if a.dtype.kind not in "biufc" or a.ndim != 2:
        raise TypeError("omega must be a square complex matrix")
    a = a.astype(_np.complex128)
    re, im, transform = _core.siegel_reduce(_np.ascontiguousarray(a.real), _np.ascontiguousarray(a.imag))
    return re + 1j * im, transform


def _rational_text(x, name):
    if isinstance(x, str):
        return x
    if isinstance(x, bool):
        raise TypeError(f"{name} must be a number")
    if isinstance(x, _Fraction):
        return f"{x.numerator}/{x.denominator}"
    if isinstance(x, _numbers.Integral):
        return str(int(x))
    if isinstance(x, _numbers.Real):
        return repr(float(x))
    raise TypeError(f"{name} must be a number or exact text such as '1/2'")


def _is_infinity(g):
    return (isinstance(g, str) and g.strip().lower() in ("inf", "infinity")) or (
        isinstance(g, float) and _math.isinf(g))


def _groups(value, per_group, name):
    """Number groups from the CLI's "x,y;x,y" text or a list; for branch points "inf" (or
    float("inf")) is the point at infinity, passed on as (inf, 0)."""
    if isinstance(value, str):  # the CLI's "x,y,r;x,y,r"
        value = [g if _is_infinity(g) else g.split(",") for g in value.split(";") if g.strip()]
    groups = []
    for g in value:
        if name == "branch" and _is_infinity(g):
            groups.append([_math.inf, 0.0])
            continue
        if isinstance(g, complex):
            g = (g.real, g.imag)
        groups.append([float(t) for t in g])
    return groups


def generate(kind, **params):
    """A reference surface of `periodmatrix generate KIND` (README "Commands"), with the CLI's
    parameter names (tau_re or "tau-re", n, m, jitter, seed, shear, diagonals, R, r, genus,
    resolution, r1, r2, refine, grading, holes=[(x, y, r), ...], branch=[(x, y) or complex or
    "inf", ...] or the CLI's text "x,y;...;inf", faces, sheets, exponents=[a1, ...]) and defaults.
    hyperelliptic with faces= is the spherical cover of `generate hyperelliptic --faces N`
    (without it, the flat cover of resolution=); cyclic (sheets=, faces=, branch=, exponents=) is
    `generate cyclic`. Returns (V, F) for embedded kinds, an IntrinsicMesh for intrinsic ones
    (flat-torus, one-vertex-torus, octagon, hyperelliptic, cyclic); analyze accepts either."""
    if not isinstance(kind, str):
        raise TypeError("kind must be a str")
    p = {}
    for key, value in params.items():
        key = key.replace("-", "_")
        if key in ("tau_re", "tau_im"):
            value = _rational_text(value, key)
        elif key == "holes":
            value = _groups(value, 3, key)
        elif key == "branch":
            value = _groups(value, 2, key)
        elif key == "exponents":
            if isinstance(value, str):
                value = [int(t) for t in value.split(",")]
            value = list(value)
            if any(isinstance(v, bool) or not isinstance(v, _numbers.Integral) for v in value):
                raise TypeError("exponents must be ints")
            value = [int(v) for v in value]
        elif key in ("n", "m", "seed", "shear", "genus", "resolution", "refine", "faces", "sheets"):
            if isinstance(value, bool) or not isinstance(value, _numbers.Integral):
                raise TypeError(f"{key} must be an int")
            value = int(value)
        elif key == "diagonals":
            if not isinstance(value, str):
                raise TypeError("diagonals must be 'uniform', 'alternating' or 'random'")
        elif isinstance(value, _numbers.Real) and not isinstance(value, bool):
            value = float(value)
        p[key] = value
    result = _core.generate(kind, p)
    if isinstance(result, dict):
        return IntrinsicMesh._from_parts(result)
    return result


def batch(inputs, out, *, client=None, **options):
    """Runs analyze over many mesh files on Dask; see periodmatrix.batch.run."""
    from . import _batch as _batch_module

    return _batch_module.run(inputs, out, client=client, **options)


def identify(results, out=None, *, tol=1e-3):
    """Pairwise Sp(2g, Z)-invariant distances among batch results; see periodmatrix.batch.identify."""
    from . import _batch as _batch_module

    return _batch_module.identify(results, out, tol=tol)

from . import _mesh  # noqa: E402  (uses IntrinsicMesh above)
