"""Turning what the user passes as a mesh into validated surfaces of the C++ library.

A mesh is a path (str or os.PathLike), a tuple (V, F) of arrays, a meshio.Mesh with "triangle"
cells, any object with .vertices and .faces (trimesh), or an IntrinsicMesh. Validation is the
library's own (lib/mesh/load.hpp: the same codes and elements as for a file); this module only
checks types, dtypes and shapes, and copies the arrays (non-contiguous and read-only arrays are
accepted).
"""

import os

import numpy as np

from . import _core
from ._errors import Error, make_error, type_error

# Where meshio takes over: files whose format the C++ readers do not know.
_MESHIO_CODES = ("unsupported_format",)


def _triangle_arrays(V, F):
    """(V, F) as C-contiguous float64 (n, 3) and int64 (m, 3) copies, or a TypeError."""
    V = np.asarray(V)
    F = np.asarray(F)
    if F.size == 0 and V.size == 0:
        raise make_error("empty_file", 10, "the mesh has no vertices and no faces")
    if V.dtype.kind != "f":
        raise type_error(f"V must have a floating-point dtype, not {V.dtype}")
    if F.dtype.kind not in "iu":
        raise type_error(f"F must have an integer dtype, not {F.dtype}")
    if V.ndim != 2 or V.shape[1] != 3:
        raise type_error(f"V must have shape (n, 3), not {V.shape}")
    if F.ndim != 2 or F.shape[1] != 3:
        raise type_error(f"F must have shape (m, 3) (triangles), not {F.shape}")
    if F.shape[0] == 0:
        raise make_error("empty_file", 10, "the mesh has no faces")
    if F.dtype.kind == "u" and F.size and F.max() > np.iinfo(np.int64).max:
        bad = int(np.argmax((F > np.iinfo(np.int64).max).any(axis=1)))
        raise make_error("index_out_of_range", 13, "vertex index out of range", f"face {bad}")
    return (np.ascontiguousarray(V, dtype=np.float64), np.ascontiguousarray(F, dtype=np.int64))


def _meshio_arrays(mesh):
    """Points and the concatenated "triangle" cell blocks of a meshio.Mesh."""
    points = np.asarray(mesh.points)
    if points.ndim == 2 and points.shape[1] == 2:  # planar meshes: z = 0
        points = np.hstack([points, np.zeros((points.shape[0], 1), dtype=points.dtype)])
    blocks, other = [], []
    for block in mesh.cells:
        kind, data = (block.type, block.data) if hasattr(block, "type") else block
        if kind == "triangle":
            blocks.append(np.asarray(data))
        elif kind not in ("vertex", "line", "line3"):
            other.append(kind)
    if not blocks:
        if other:
            raise make_error("non_triangular_face", 14, "the meshio mesh has no triangle cells", other[0])
        raise make_error("empty_file", 10, "the meshio mesh has no triangle cells")
    if other:
        raise make_error("non_triangular_face", 14, "the meshio mesh has non-triangle cells", other[0])
    return points, np.concatenate(blocks)


def _is_meshio(mesh):
    try:
        import meshio
    except ImportError:
        return False
    return isinstance(mesh, meshio.Mesh)


def _read_with_meshio(path):
    try:
        import meshio
    except ImportError:
        return None
    try:
        mesh = meshio.read(path)
    except Exception as exc:  # meshio raises many types; report them as the library would
        raise make_error("unsupported_format", 4, f"neither the built-in readers nor meshio read it ({exc})", path)
    return _meshio_arrays(mesh)


def load(mesh, allow_nonorientable=False):
    """list of _core.Surface, one per connected component, in the input's numbering."""
    from . import IntrinsicMesh  # the class lives in __init__ (public)

    if isinstance(mesh, IntrinsicMesh):
        return mesh._load(allow_nonorientable)
    if isinstance(mesh, (str, os.PathLike)):
        path = os.fsdecode(os.fspath(mesh))
        try:
            return _core.load_path(path, allow_nonorientable)
        except Error as err:
            if err.code not in _MESHIO_CODES or not os.path.isfile(path):
                raise
            arrays = _read_with_meshio(path)
            if arrays is None:
                raise
        V, F = _triangle_arrays(*arrays)
        return _core.load_triangles(V, F, allow_nonorientable)
    if isinstance(mesh, bytes):
        raise type_error("a path must be str or os.PathLike, not bytes")
    if isinstance(mesh, tuple) and len(mesh) == 2:
        V, F = _triangle_arrays(*mesh)
    elif _is_meshio(mesh):
        V, F = _triangle_arrays(*_meshio_arrays(mesh))
    elif hasattr(mesh, "vertices") and hasattr(mesh, "faces"):
        V, F = _triangle_arrays(mesh.vertices, mesh.faces)
    else:
        raise type_error(
            "mesh must be a path, a tuple (V, F), a meshio.Mesh, an object with .vertices and .faces, "
            f"or a periodmatrix.IntrinsicMesh, not {type(mesh).__name__}")
    return _core.load_triangles(V, F, allow_nonorientable)
