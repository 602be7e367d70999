"""Shared fixtures of the Python tests: the CLI binary, generated meshes, a genus-2 result.

Run through ctest ("python: ..."), which sets PYTHONPATH=build/python and PM_CLI; by hand:
PYTHONPATH=build/python PM_CLI=build/bin/periodmatrix /usr/bin/python3 -m pytest tests/python
"""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import periodmatrix

SOURCE_DIR = pathlib.Path(os.environ.get("PM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BUILD_DIR = pathlib.Path(os.environ.get("PM_BUILD_DIR", SOURCE_DIR / "build"))
CLI = pathlib.Path(os.environ.get("PM_CLI", BUILD_DIR / "bin" / "periodmatrix"))
DATA = SOURCE_DIR / "tests" / "data"


def run_cli(*args, check=True):
    """Runs the CLI; returns (status, stdout, stderr)."""
    p = subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True, timeout=300)
    if check and p.returncode != 0:
        raise AssertionError(f"periodmatrix {' '.join(map(str, args))} -> {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(run_cli(*args)[1])


J1 = np.array([[0, 1], [-1, 0]], dtype=np.int64)


def symplectic_J(g):
    J = np.zeros((2 * g, 2 * g), dtype=np.int64)
    J[:g, g:] = np.eye(g, dtype=np.int64)
    J[g:, :g] = -np.eye(g, dtype=np.int64)
    return J


def act(M, omega):
    """M . Omega = (C + D Omega)(A + B Omega)^-1 (proofs/conventions.md)."""
    g = omega.shape[0]
    A, B, C, D = M[:g, :g], M[:g, g:], M[g:, :g], M[g:, g:]
    return (C + D @ omega) @ np.linalg.inv(A + B @ omega)


@pytest.fixture(scope="session")
def meshes(tmp_path_factory):
    """Mesh files written by the CLI's generate (the same doubles as Python's generate)."""
    if not CLI.exists():
        pytest.skip(f"CLI not built at {CLI}")
    d = tmp_path_factory.mktemp("meshes")
    files = {
        "genus2": ("genus", "--genus", 2, "--resolution", 3, "-o", d / "genus2.off"),
        "torus": ("torus", "--n", 16, "--m", 8, "-o", d / "torus.obj"),
        "annulus": ("annulus", "--r1", 1, "--r2", 3, "--n", 4, "--m", 16, "-o", d / "annulus.ply"),
        "flat": ("flat-torus", "--tau-re", "0.3", "--tau-im", "1.7", "--n", 5, "--m", 4, "--jitter", 0.1,
                 "-o", d / "flat.pmi"),
        "octagon": ("octagon", "--refine", 1, "-o", d / "octagon.pmi"),
    }
    out = {}
    for name, args in files.items():
        run_cli("generate", *args)
        out[name] = args[-1]
    return out


def reduced_tau(analysis):
    """The SL(2, Z)-reduced modulus of a genus-1 result."""
    reduced, _ = periodmatrix.siegel_reduce(analysis.omega)
    return complex(reduced[0, 0])
