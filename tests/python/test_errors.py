"""Bad input never crashes the interpreter: a periodmatrix.Error with its code, or a TypeError."""
import numpy as np
import pytest

import periodmatrix
from conftest import DATA

V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
F = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])  # a tetrahedron (genus 0)


def expect(code, status, mesh, **kw):
    with pytest.raises(periodmatrix.Error) as e:
        periodmatrix.analyze(mesh, **kw)
    assert e.value.code == code and e.value.exit_status == status, str(e.value)
    assert isinstance(e.value, ValueError) and isinstance(e.value.element, str)
    return e.value


def test_tetrahedron_is_fine():
    [a] = periodmatrix.analyze((V, F))
    assert a.genus == 0 and a.omega.shape == (0, 0)


def test_nan_and_inf_coordinates():
    for bad in (np.nan, np.inf):
        W = V.copy()
        W[2, 1] = bad
        e = expect("non_finite_coordinate", 17, (W, F))
        assert "2" in e.element


def test_indices_out_of_range_or_negative():
    for bad in (4, -1, 2**40, np.iinfo(np.int64).max):
        G = F.copy()
        G[3, 1] = bad
        e = expect("index_out_of_range", 13, (V, G))
        assert "3" in e.element
    G = F.astype(np.uint64)
    G[1, 0] = np.iinfo(np.uint64).max
    expect("index_out_of_range", 13, (V, G))


@pytest.mark.parametrize("mesh", [
    (V[:, :2], F), (V, F[:, :2]), (V.ravel(), F), (V, F.ravel()), (V[None], F),
    (V, F.astype(float)), (V.astype(int), F), (V.astype(complex), F), (V, F.astype(bool)),
    (V.astype(str), F), (V, np.array([["a", "b", "c"]])), 42, None, b"mesh.off", (V,), object(),
])
def test_wrong_types_shapes_dtypes(mesh):
    with pytest.raises(TypeError):
        periodmatrix.analyze(mesh)


def test_quads_are_a_type_error_that_is_also_an_error():
    quads = np.array([[0, 1, 2, 3]])
    with pytest.raises(TypeError) as e:
        periodmatrix.analyze((V, quads))
    assert isinstance(e.value, periodmatrix.Error) and e.value.code == "usage"


def test_empty_meshes():
    expect("empty_file", 10, (np.zeros((0, 3)), np.zeros((0, 3), dtype=int)))
    expect("empty_file", 10, (V, np.zeros((0, 3), dtype=int)))
    expect("empty_file", 10, ([], []))
    expect("empty_file", 10, DATA / "broken" / "empty.off")


def test_non_manifold_and_degenerate():
    Vn = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]], dtype=float)
    Fn = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])  # three faces on edge (0, 1)
    e = expect("non_manifold_edge", 19, (Vn, Fn))
    assert "0" in e.element and "1" in e.element
    Fd = np.array([[0, 1, 2], [0, 2, 1]])
    expect("duplicate_face", 16, (V, Fd))
    Vc = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], dtype=float)
    expect("degenerate_face", 18, (Vc, np.array([[0, 1, 2]])))
    expect("repeated_index", 15, (V, np.array([[0, 0, 1]])))


def test_files():
    expect("io", 3, "/nonexistent/dir/mesh.off")
    expect("io", 3, DATA / "no_such_file.obj")
    expect("non_manifold_edge", 19, DATA / "broken" / "non_manifold_edge.off")
    expect("truncated_file", 11, DATA / "broken" / "truncated.off")
    expect("count_too_large", 22, DATA / "broken" / "huge_count.ply")
    expect("invalid_length", 23, DATA / "broken" / "invalid_length.pmi")


def test_unknown_format(tmp_path):
    p = tmp_path / "mesh.xyzzy"
    p.write_text("not a mesh\n")
    expect("unsupported_format", 4, p)


def test_bad_options(tmp_path):
    expect("unsupported_precision", 35, (V, F), precision="quad")
    expect("unsupported_precision", 35, (V, F), precision=5)
    expect("usage", 2, (V, F), method="best")
    expect("usage", 2, (V, F), solver="magic")
    with pytest.raises(TypeError):
        periodmatrix.analyze((V, F), precision=1.5)
    with pytest.raises(TypeError):
        periodmatrix.analyze((V, F), cycles="0 1 2")


def test_open_surface_without_doubling():
    mesh = periodmatrix.generate("annulus", n=2, m=8)
    expect("open_surface", 33, mesh, double_open=False)


def test_bad_cycles():
    mesh = periodmatrix.generate("torus", n=8, m=4)
    expect("bad_cycles", 30, mesh, cycles=[[0, 1, 0]])
    expect("bad_cycles", 30, mesh, cycles=[[0, 99999, 0], [0, 1, 0]])


def test_intrinsic_mesh_errors():
    faces = np.array([[0, 1, 2], [0, 2, 1]])
    with pytest.raises(periodmatrix.Error) as e:
        periodmatrix.IntrinsicMesh(faces, [1.0, -1.0, 1.0])
    assert e.value.code == "invalid_length" and e.value.element == "edge 1"
    with pytest.raises(periodmatrix.Error) as e:
        periodmatrix.IntrinsicMesh(faces, [1.0, np.nan, 1.0])
    assert e.value.code == "invalid_length"
    with pytest.raises(TypeError):
        periodmatrix.IntrinsicMesh(faces, [1.0, 1.0])
    with pytest.raises(TypeError):
        periodmatrix.IntrinsicMesh(faces.astype(float), [1.0, 1.0, 1.0])
    with pytest.raises(periodmatrix.Error) as e:
        periodmatrix.IntrinsicMesh(np.array([[0, -1, 2]]), [1.0, 1.0, 1.0])
    assert e.value.code == "index_out_of_range"
    # violated triangle inequality: a degenerate face of the intrinsic metric
    expect("degenerate_face", 18, periodmatrix.IntrinsicMesh(faces, [1.0, 1.0, 3.0]))
    # a sphere of two triangles is valid (genus 0)
    [a] = periodmatrix.analyze(periodmatrix.IntrinsicMesh(faces, [1.0, 1.0, 1.0]))
    assert a.genus == 0


def test_compare_and_siegel_bad_input():
    with pytest.raises(TypeError):
        periodmatrix.compare(np.ones((2, 3)), np.ones((2, 3)))
    with pytest.raises(periodmatrix.Error):
        periodmatrix.compare(np.array([[1j]]), np.array([[1j, 0], [0, 1j]]))  # genera differ
    with pytest.raises(periodmatrix.Error):
        periodmatrix.compare(np.array([[1j]]), np.array([[1j]]), tol=-1)
    with pytest.raises(periodmatrix.Error):
        periodmatrix.siegel_reduce(np.array([[1 - 1j]]))  # Im not positive
    with pytest.raises(periodmatrix.Error):
        periodmatrix.siegel_reduce(np.array([[np.nan + 1j]]))
    with pytest.raises(TypeError):
        periodmatrix.siegel_reduce(np.ones((2, 3)) * 1j)
