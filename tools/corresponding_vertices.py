#!/usr/bin/python3
"""Corresponding feature vertices on two triangulations of one object (seed Section 6.3).

  corresponding_vertices.py MESH_A MESH_B SPEC [SPEC ...]

Each SPEC names a feature point on MESH_A: "+x", "-y", "+z", ... (the vertex extreme in that
direction), "dir:DX,DY,DZ" (extreme along a direction), or "v:INDEX" (a vertex of MESH_A). Both
bounding boxes are normalised to [0,1]^3 (same pose assumed, any scale); for each feature the
vertex of MESH_B nearest to its normalised position is reported. Prints the comma-separated
0-based vertex lists for `periodmatrix period --punch` on A and B, the scale ratio of B to A
(bounding-box diagonal), and each match's distance in units of A's diagonal.
"""
import sys

import numpy as np

sys.path.insert(0, __file__.rsplit("/", 1)[0])
import render  # noqa: E402


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    va, _, _ = render.read_mesh(sys.argv[1])
    vb, _, _ = render.read_mesh(sys.argv[2])
    lo_a, hi_a = va.min(axis=0), va.max(axis=0)
    lo_b, hi_b = vb.min(axis=0), vb.max(axis=0)
    na = (va - lo_a) / (hi_a - lo_a)
    nb = (vb - lo_b) / (hi_b - lo_b)
    ia, ib = [], []
    for spec in sys.argv[3:]:
        if spec.startswith("v:"):
            i = int(spec[2:])
        else:
            if spec.startswith("dir:"):
                d = np.array([float(x) for x in spec[4:].split(",")])
            else:
                d = np.zeros(3)
                d["xyz".index(spec[1])] = 1.0 if spec[0] == "+" else -1.0
            i = int(np.argmax(na @ d))
        j = int(np.argmin(np.linalg.norm(nb - na[i], axis=1)))
        dist = np.linalg.norm((nb[j] - na[i]) * (hi_a - lo_a)) / np.linalg.norm(hi_a - lo_a)
        print(f"# {spec}: A vertex {i} -> B vertex {j}, mismatch {dist:.2e} of A's diagonal")
        ia.append(i)
        ib.append(j)
    ratio = np.linalg.norm(hi_b - lo_b) / np.linalg.norm(hi_a - lo_a)
    print("A", ",".join(map(str, ia)))
    print("B", ",".join(map(str, ib)))
    print(f"scale_B_over_A {ratio:.6g}")


if __name__ == "__main__":
    main()
