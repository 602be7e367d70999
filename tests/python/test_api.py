"""The Python API: exact mathematics, agreement with the CLI to the last digit, every input kind."""
import json
import os
import pickle

import numpy as np
import pytest

import periodmatrix
from conftest import CLI, DATA, act, cli_json, reduced_tau, run_cli, symplectic_J

TAU = 0.3 + 1.7j


def test_flat_torus_tau_to_rounding():
    # The discrete harmonic forms of a flat torus are the constant forms for any triangulation
    # (proofs/flat-torus.md): tau comes back to rounding, also on a jittered grid.
    mesh = periodmatrix.generate("flat-torus", tau_re="0.3", tau_im="1.7", n=6, m=5, jitter=0.1, seed=3)
    assert isinstance(mesh, periodmatrix.IntrinsicMesh)
    [a] = periodmatrix.analyze(mesh)
    assert a.genus == 1 and a.omega.shape == (1, 1) and a.omega.dtype == np.complex128
    assert abs(reduced_tau(a) - TAU) < 1e-12
    for name, omega in a.methods.items():
        assert omega.dtype == np.complex128
        reduced, _ = periodmatrix.siegel_reduce(omega)
        assert abs(reduced[0, 0] - TAU) < 1e-11, name


def test_hand_built_intrinsic_torus_and_documented_edge_numbering():
    # A 3 x 4 grid of the lattice Z + tau Z, faces as vertex triples; edges numbered as
    # IntrinsicMesh documents (first appearance), lengths from the lattice vectors.
    n, m = 3, 4
    tau = 0.5 + 1.0j
    vid = lambda i, j: (i % n) + n * (j % m)
    faces = []
    for j in range(m):
        for i in range(n):
            faces.append((vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)))
            faces.append((vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)))
    faces = np.array(faces)
    edges, face_edges = periodmatrix.IntrinsicMesh.number_edges(faces)
    assert edges.shape == (3 * n * m, 2)
    pos = lambda v: (v % n) / n + (v // n) / m * tau
    lengths = np.empty(len(edges))
    for f in range(len(faces)):
        for i in range(3):
            ref = face_edges[f, i]
            k = ref if ref >= 0 else ~ref
            # the side's vector, unwrapped: corners i -> i+1 within one cell
            u, v = faces[f, i], faces[f, (i + 1) % 3]
            du = ((v % n) - (u % n)) % n
            dv = ((v // n) - (u // n)) % m
            du = du - n if du > 1 else du
            dv = dv - m if dv > 1 else dv
            lengths[k] = abs(du / n + dv / m * tau)
    [a] = periodmatrix.analyze(periodmatrix.IntrinsicMesh(faces, lengths))
    assert a.genus == 1 and a.vertices == n * m and a.edges == 3 * n * m
    assert abs(reduced_tau(a) - tau) < 1e-12 or abs(reduced_tau(a) - (tau - 1)) < 1e-12


def test_one_vertex_torus_through_face_edges():
    mesh = periodmatrix.generate("one-vertex-torus", tau_re="1/2", tau_im=1)
    assert mesh.num_vertices == 1 and mesh.edges.shape == (3, 2)
    rebuilt = periodmatrix.IntrinsicMesh(mesh.faces, mesh.lengths, face_edges=mesh.face_edges)
    for m in (mesh, rebuilt):
        [a] = periodmatrix.analyze(m)
        t = reduced_tau(a)
        assert min(abs(t - (0.5 + 1j)), abs(t - (-0.5 + 1j))) < 1e-13


def test_riemann_bilinear_relations_genus2(meshes):
    [a] = periodmatrix.analyze(meshes["genus2"])
    g = a.genus
    assert g == 2 and a.omega.shape == (2, 2)
    assert a.euler_characteristic == 2 - 2 * g == a.vertices - a.edges + a.faces
    assert a.orientable is True and a.boundary_loops == 0 and a.betti == [1, 4, 1]
    # a . b = delta exactly: the intersection matrix of the basis is J.
    assert a.intersection_matrix.dtype == np.int64
    assert np.array_equal(a.intersection_matrix, symplectic_J(g))
    assert len(a.cycles) == 2 * g and all(c[0] == c[-1] for c in a.cycles)
    om = a.omega
    assert np.max(np.abs(om - om.T)) < 1e-12 * np.max(np.abs(om))
    assert np.linalg.eigvalsh((om.imag + om.imag.T) / 2).min() > 0
    assert a.diagnostics["lambda_min_im"] > 0
    assert all(isinstance(v, float) for v in a.diagnostics.values())
    # Loewner enclosure of Im Omega of the polyhedral surface (proofs/bounds.md).
    lo, up = a.bounds["im_lower"], a.bounds["im_upper"]
    y = (om.imag + om.imag.T) / 2
    assert np.linalg.eigvalsh(y - lo).min() > -1e-10 and np.linalg.eigvalsh(up - y).min() > -1e-10
    assert set(a.methods) == {"energy", "gwy", "gwy_reading2"}
    assert np.array_equal(a.methods["energy"], om)
    assert a.precision == "double" and a.correct_digits >= 3


def _component(doc, i=0):
    return doc["components"][i]


@pytest.mark.parametrize("name,precision", [("genus2", "double"), ("torus", "double"), ("annulus", "double"),
                                            ("flat", "double"), ("octagon", "double"), ("genus2", 128),
                                            ("flat", "float128")])
def test_same_decimal_strings_as_cli(meshes, name, precision):
    path = meshes[name]
    doc = cli_json("period", path, "--json", "--quiet", "--precision", precision)
    [a] = periodmatrix.analyze(path, precision=precision)
    c = _component(doc)
    assert a.omega_decimal == c["period_matrix"]
    assert a.cycles == c["cycles"]  # [vertex, sheet] pairs on the doubled annulus
    assert a.intersection_matrix.tolist() == c["intersection_matrix"]
    assert a.precision == c["precision"]
    mine = json.loads(a.to_json())
    for key in ("period_matrix", "bounds", "genus", "betti", "torsion", "cycles", "methods"):
        if key == "methods":
            for m in c["methods"]:
                assert mine["methods"][m]["period_matrix"] == c["methods"][m]["period_matrix"]
        else:
            assert mine[key] == c[key], key
    # omega is the decimal text rounded to double
    re = np.array([[float(x) for x in row] for row in c["period_matrix"]["re"]])
    im = np.array([[float(x) for x in row] for row in c["period_matrix"]["im"]])
    assert np.array_equal(a.omega, re + 1j * im)


def test_annulus_double_cycles_are_vertex_sheet_pairs(meshes):
    [a] = periodmatrix.analyze(meshes["annulus"])
    assert a.boundary_loops == 2 and a.genus == 0
    assert a.omega.shape == (1, 1)
    assert all(len(p) == 2 and p[1] in (0, 1) for c in a.cycles for p in c)
    # tau of the doubled annulus is i log(r2/r1)/pi (proofs/reference-surfaces.md); coarse mesh
    assert abs(a.omega[0, 0].real) < 1e-12
    assert abs(a.omega[0, 0].imag - np.log(3) / np.pi) < 0.05 * np.log(3) / np.pi


def test_precisions_agree_and_mpmath_is_exact(meshes):
    import mpmath

    [d] = periodmatrix.analyze(meshes["genus2"])
    [h] = periodmatrix.analyze(meshes["genus2"], precision=160)
    assert h.precision_bits >= 160 and "MPFR" in h.precision
    assert np.max(np.abs(d.omega - h.omega)) < 1e-10
    M = h.omega_mpmath()
    with mpmath.workprec(h.precision_bits):
        for i in range(2):
            for k in range(2):
                # the decimal strings read back at 160 bits are the working values exactly
                assert M[i, k].real == mpmath.mpf(h.omega_decimal["re"][i][k])
                assert M[i, k].imag == mpmath.mpf(h.omega_decimal["im"][i][k])
                assert abs(complex(M[i, k]) - h.omega[i, k]) <= 1e-15 * abs(h.omega[i, k])
    Md = d.omega_mpmath()
    assert complex(Md[0, 1]) == d.omega[0, 1]


def test_every_input_kind_gives_the_same_digits(meshes, tmp_path):
    path = meshes["torus"]
    [ref] = periodmatrix.analyze(path)
    V, F = periodmatrix.generate("torus", n=16, m=8)
    assert V.dtype == np.float64 and V.shape[1] == 3 and F.dtype == np.int64 and F.shape[1] == 3

    class Obj:  # trimesh-like
        vertices, faces = V, F

    ro_V, ro_F = V.copy(), F.copy()
    ro_V.setflags(write=False)
    ro_F.setflags(write=False)
    big = np.zeros((V.shape[0], 6))
    big[:, ::2] = V  # non-contiguous view
    kinds = {
        "str": str(path), "pathlike": path, "tuple": (V, F), "object": Obj(), "read-only": (ro_V, ro_F),
        "non-contiguous": (big[:, ::2], np.asfortranarray(F)), "int32 faces": (V, F.astype(np.int32)),
        "lists": (V.tolist(), F.tolist()),
    }
    import meshio
    kinds["meshio.Mesh"] = meshio.Mesh(V, [("triangle", F)])
    vtk = tmp_path / "torus.vtu"  # a format only meshio reads
    meshio.write(str(vtk), meshio.Mesh(V, [("triangle", F)]))
    kinds["meshio file"] = vtk
    for name, mesh in kinds.items():
        [a] = periodmatrix.analyze(mesh)
        assert a.omega_decimal == ref.omega_decimal, name
        assert a.cycles == ref.cycles, name


def test_generated_intrinsic_mesh_equals_the_cli_file(meshes):
    mesh = periodmatrix.generate("flat-torus", tau_re="0.3", tau_im="1.7", n=5, m=4, jitter=0.1)
    [a] = periodmatrix.analyze(mesh)
    [b] = periodmatrix.analyze(meshes["flat"])
    assert a.omega_decimal == b.omega_decimal
    oc = periodmatrix.generate("octagon", refine=1)
    [c] = periodmatrix.analyze(oc)
    [d] = periodmatrix.analyze(meshes["octagon"])
    assert c.omega_decimal == d.omega_decimal and c.genus == 2


@pytest.mark.parametrize("kind,params,genus", [
    ("flat-torus", {"n": 3, "m": 3}, 1), ("one-vertex-torus", {"tau_re": 0.25, "tau_im": 2}, 1),
    ("torus", {"n": 12, "m": 6}, 1), ("genus", {"genus": 3, "resolution": 2}, 3), ("default", {}, 2),
    ("annulus", {"n": 3, "m": 12}, 0), ("octagon", {"refine": 0}, 2),
    ("disk-holes", {"holes": [(0.0, 0.0, 0.3)], "resolution": 8}, 0),
    ("hyperelliptic", {"branch": [(-1, 0), (-0.3, 0.2), (0.4, 0), (1, 0.1)], "resolution": 6}, 1),
    ("hyperelliptic", {"branch": [(0, 0), (1, 0), (-1, 0), (0, 1), (0, -1), "inf"], "faces": 1500}, 2),
    ("cyclic", {"sheets": 3, "branch": [(0, 0), (1, 0), (-1, 0), (0, 1)], "faces": 1500}, 3),
])
def test_generate_kinds(kind, params, genus):
    mesh = periodmatrix.generate(kind, **params)
    assert isinstance(mesh, (tuple, periodmatrix.IntrinsicMesh))
    [a] = periodmatrix.analyze(mesh)
    assert a.genus == genus
    g = a.omega.shape[0]
    assert np.array_equal(a.intersection_matrix, symplectic_J(g)) or g == 0
    if g:
        assert np.linalg.eigvalsh(a.omega.imag).min() > 0


@pytest.mark.parametrize("kind,cli,params", [
    ("hyperelliptic", ["--branch", "0,0;1,0;-1,0;0,1;0,-1;inf", "--faces", 2000],
     {"branch": "0,0;1,0;-1,0;0,1;0,-1;inf", "faces": 2000}),
    ("cyclic", ["--sheets", 7, "--branch", "0,0;1,0", "--exponents", "1,2", "--faces", 2000],
     {"sheets": 7, "branch": [(0, 0), (1, 0)], "exponents": [1, 2], "faces": 2000}),
])
def test_generated_branched_cover_equals_the_cli_file(tmp_path, kind, cli, params):
    if not CLI.exists():
        pytest.skip(f"CLI not built at {CLI}")
    path = tmp_path / f"{kind}.pmi"
    run_cli("generate", kind, *cli, "-o", path)
    [a] = periodmatrix.analyze(periodmatrix.generate(kind, **params))
    [b] = periodmatrix.analyze(str(path))
    assert a.omega_decimal == b.omega_decimal and a.genus == b.genus == (2 if kind == "hyperelliptic" else 3)


def test_generate_branched_cover_errors():
    with pytest.raises(periodmatrix.Error) as e:  # infinity needs the spherical cover
        periodmatrix.generate("hyperelliptic", branch=[(0, 0), (1, 0), (2, 0), "inf"], resolution=4)
    assert e.value.code == "usage"
    with pytest.raises(periodmatrix.Error):  # cyclic needs sheets= and faces=
        periodmatrix.generate("cyclic", branch=[(0, 0), (1, 0), (2, 0)], faces=1000)
    with pytest.raises(periodmatrix.Error):  # gcd(a, n) = 1 at every branch point (cyclic_curve)
        periodmatrix.generate("cyclic", sheets=4, branch=[(0, 0), (1, 0), (2, 0)], exponents=[2, 1, 1], faces=1000)
    with pytest.raises(periodmatrix.Error):
        periodmatrix.generate("hyperelliptic", branch="0,0;1,0;2,0", faces=2**40)
    with pytest.raises(TypeError):
        periodmatrix.generate("cyclic", sheets=3, branch=[(0, 0), (1, 0), (2, 0)], exponents=[1.5], faces=1000)


def test_generate_rejects_unknown_kind_and_parameter():
    with pytest.raises(periodmatrix.Error) as e:
        periodmatrix.generate("sphere")
    assert e.value.code == "usage"
    with pytest.raises(periodmatrix.Error):
        periodmatrix.generate("torus", radius=3)
    with pytest.raises(TypeError):
        periodmatrix.generate("torus", n=2.5)


def test_siegel_reduce_is_a_symplectic_action():
    omega = np.array([[0.3 + 0.2j, 0.1 + 0.05j], [0.1 + 0.05j, 2.7 + 1.4j]])
    reduced, M = periodmatrix.siegel_reduce(omega)
    assert M.dtype == np.int64 and M.shape == (4, 4)
    assert np.array_equal(M.T @ symplectic_J(2) @ M, symplectic_J(2))
    assert np.max(np.abs(act(M, omega) - reduced)) < 1e-12
    assert np.all(np.abs(reduced.real) <= 0.5 + 1e-12) and reduced[0, 0].imag >= np.sqrt(3) / 2 - 1e-12


def test_compare_is_basis_independent_and_matches_cli(meshes, tmp_path):
    [a] = periodmatrix.analyze(meshes["genus2"])
    I, Z = np.eye(2, dtype=np.int64), np.zeros((2, 2), dtype=np.int64)
    S = np.array([[1, 0], [0, -2]])
    U, Uinv = np.array([[1, 1], [0, 1]]), np.array([[1, -1], [0, 1]])
    M = symplectic_J(2) @ np.block([[I, Z], [S, I]]) @ np.block([[Uinv, Z], [Z, U.T]])
    assert np.array_equal(M.T @ symplectic_J(2) @ M, symplectic_J(2))
    moved = act(M, a.omega)
    r = periodmatrix.compare(a.omega, moved)
    assert r.equivalent and not r.mirror and r.distance < 1e-10
    assert np.max(np.abs(act(r.transform, a.omega) - moved)) < 1e-9
    mirror = periodmatrix.compare(a.omega, -np.conj(a.omega))
    assert mirror.equivalent and mirror.mirror
    # The CLI on the two JSON results gives the same fields and the same document.
    [b] = periodmatrix.analyze(meshes["genus2"], precision=128)
    [c] = periodmatrix.analyze(periodmatrix.generate("genus", genus=2, resolution=4))
    for other in (b, a, c):
        fa, fb = tmp_path / "a.json", tmp_path / "b.json"
        fa.write_text(json.dumps({"components": [json.loads(a.to_json())]}))
        fb.write_text(json.dumps({"components": [json.loads(other.to_json())]}))
        status, out, _ = run_cli("compare", fa, fb, "--json", "--tol", "1e-8", check=False)
        cli = json.loads(out)
        mine = periodmatrix.compare(a, other, tol=1e-8)
        assert mine.equivalent == cli["equivalent"] and mine.mirror == cli["mirror"]
        assert mine.transform.tolist() == cli["transform"]
        assert mine.distance == float(cli["distance"])
        assert json.loads(mine.to_json()) == cli
        assert status == (0 if cli["equivalent"] else 1)
        assert cli["equivalent"] == (other is not c)


def test_topology_of_non_orientable_and_open_surfaces():
    [k] = periodmatrix.topology(DATA / "cli" / "klein_bottle.off")
    assert k.genus is None and k.orientable is False
    assert k.betti == [1, 1, 0] and k.torsion == [[], [2], []]
    cli = cli_json("topology", DATA / "cli" / "klein_bottle.off", "--json")["components"][0]
    assert json.loads(k.to_json()) == cli
    [m] = periodmatrix.topology(DATA / "broken" / "mobius.off")
    assert m.boundary_loops == 1 and m.betti == [1, 1, 0]
    with pytest.raises(periodmatrix.Error) as e:
        periodmatrix.analyze(DATA / "cli" / "klein_bottle.off")
    assert e.value.code == "non_orientable" and e.value.exit_status == 21


def test_several_components():
    V, F = periodmatrix.generate("torus", n=8, m=4)
    V2 = np.vstack([V, V + [10, 0, 0]])
    F2 = np.vstack([F, F + len(V)])
    both = periodmatrix.analyze((V2, F2))
    assert [a.component for a in both] == [0, 1]
    assert np.max(np.abs(both[0].omega - both[1].omega)) < 1e-10  # a translated copy
    [t] = periodmatrix.topology((V2, F2))[:1]
    assert t.genus == 1
    with pytest.raises(periodmatrix.Error) as e:
        periodmatrix.period_matrix((V2, F2))
    assert e.value.code == "several_components" and isinstance(e.value, ValueError)
    one = periodmatrix.period_matrix((V, F))
    assert one.genus == 1


def test_user_cycles_give_the_transformed_matrix(meshes):
    [a] = periodmatrix.analyze(meshes["torus"])
    a_cycle, b_cycle = a.cycles
    # (a', b') = (b, -a): a'.b' = +1 again; Omega' = -1/Omega
    reversed_a = list(reversed(a_cycle))
    [c] = periodmatrix.analyze(meshes["torus"], cycles=[b_cycle, reversed_a])
    assert np.array_equal(c.intersection_matrix, symplectic_J(1))
    assert abs(c.omega[0, 0] - (-1 / a.omega[0, 0])) < 1e-9


def test_error_is_picklable_value_error():
    with pytest.raises(periodmatrix.Error) as e:
        periodmatrix.analyze(DATA / "broken" / "non_manifold_edge.off")
    err = pickle.loads(pickle.dumps(e.value))
    assert isinstance(err, ValueError)
    assert (err.code, err.exit_status, err.element, str(err)) == (
        e.value.code, e.value.exit_status, e.value.element, str(e.value))


def test_stl_file_is_read_by_the_library(meshes, tmp_path):
    stl = tmp_path / "torus.stl"  # an ASCII triangle soup: every vertex repeated per face
    V, F = periodmatrix.generate("torus", n=16, m=8)
    with open(stl, "w") as f:
        f.write("solid torus\n")
        for t in F:
            f.write("facet normal 0 0 0\nouter loop\n")
            f.writelines(f"vertex {V[v][0]!r} {V[v][1]!r} {V[v][2]!r}\n" for v in t)
            f.write("endloop\nendfacet\n")
        f.write("endsolid torus\n")
    [a] = periodmatrix.analyze(stl)
    [b] = periodmatrix.analyze(meshes["torus"])
    assert (a.vertices, a.faces, a.genus) == (b.vertices, b.faces, 1)  # welded exactly
    assert abs(reduced_tau(a) - reduced_tau(b)) < 1e-12
    doc = cli_json("period", stl, "--json", "--quiet")
    assert a.omega_decimal == doc["components"][0]["period_matrix"]
