#!/usr/bin/python3
"""Headless pictures of period-matrix computations (seed Figures 6.1, 6.3, 6.4).

Needs the Debian packages python3-numpy and python3-matplotlib (Agg backend, no display).

  render.py loops   MESH --json PERIOD.json [--component 0] --out PNG [view options]
      the canonical basis loops of `periodmatrix period MESH --json` (field "cycles": vertex
      lists, or [vertex, sheet] pairs on a double) drawn on the mesh: a-cycles red, b-cycles
      blue, thick polylines offset slightly along the vertex normal; hidden parts are hidden.
  render.py loops   MESH --ply cycles.ply --out PNG        the same from bench_export_param's PLY
  render.py checker form0.obj [form1.obj ...] --out PNG [--subdiv N] [view options]
      the checkerboard texture of each holomorphic form (OBJ with per-corner vt from
      bench_export_param): a face point with texture coordinate vt is dark iff
      floor(2 vt_u) + floor(2 vt_v) is odd (the 2x2 tile of checker.png); one panel per file.
  render.py uvplot  form0.obj --out PNG                    the cut surface's parameter domain
  render.py checker-png --out checker.png                  the 2x2 checker tile for OBJ viewers

view options: --elev DEG --azim DEG (camera direction), --size INCHES, --dpi N, --title TEXT.
Rendering is orthographic with Lambert shading and painter's-algorithm depth order.
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402


# ---- input ---------------------------------------------------------------------------------

def read_off(path):
    with open(path) as f:
        tokens = []
        for line in f:
            line = line.split("#", 1)[0]
            tokens.extend(line.split())
    i = 1 if tokens[0].upper().endswith("OFF") else 0
    nv, nf = int(tokens[i]), int(tokens[i + 1])
    i += 3
    v = np.array(tokens[i:i + 3 * nv], dtype=float).reshape(nv, 3)
    i += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[i])
        idx = [int(t) for t in tokens[i + 1:i + 1 + k]]
        i += 1 + k
        for j in range(1, k - 1):  # fan triangulation (the library rejects polygons anyway)
            faces.append((idx[0], idx[j], idx[j + 1]))
    return v, np.array(faces, dtype=int), None


def read_obj(path):
    """Vertices, triangles, and per-corner texture coordinates (F x 3 x 2) or None."""
    v, vt, faces, fvt = [], [], [], []
    with open(path) as f:
        for line in f:
            p = line.split()
            if not p:
                continue
            if p[0] == "v":
                v.append([float(x) for x in p[1:4]])
            elif p[0] == "vt":
                vt.append([float(x) for x in p[1:3]])
            elif p[0] == "f":
                corners = [c.split("/") for c in p[1:]]
                vi = [int(c[0]) - 1 for c in corners]
                ti = [int(c[1]) - 1 if len(c) > 1 and c[1] else -1 for c in corners]
                for j in range(1, len(vi) - 1):
                    faces.append((vi[0], vi[j], vi[j + 1]))
                    fvt.append((ti[0], ti[j], ti[j + 1]))
    v = np.array(v, dtype=float)
    faces = np.array(faces, dtype=int)
    uv = None
    if vt and all(t >= 0 for c in fvt for t in c):
        uv = np.array(vt, dtype=float)[np.array(fvt, dtype=int)]
    return v, faces, uv


def read_mesh(path):
    low = path.lower()
    if low.endswith(".off"):
        return read_off(path)
    if low.endswith(".obj"):
        return read_obj(path)
    sys.exit("render.py: mesh must be .off or .obj: " + path)


def read_cycles_ply(path):
    """Polylines of bench_export_param's cycles.ply: list of (points N x 3, loop index)."""
    with open(path) as f:
        lines = f.read().splitlines()
    nv = ne = 0
    k = 0
    while lines[k] != "end_header":
        p = lines[k].split()
        if p[:2] == ["element", "vertex"]:
            nv = int(p[2])
        if p[:2] == ["element", "edge"]:
            ne = int(p[2])
        k += 1
    k += 1
    pts = np.array([[float(x) for x in lines[k + i].split()[:3]] for i in range(nv)])
    edges = [tuple(int(x) for x in lines[k + nv + i].split()) for i in range(ne)]
    loops = {}
    for a, b, loop in edges:
        loops.setdefault(loop, []).append((a, b))
    out = []
    for loop in sorted(loops):
        idx = [loops[loop][0][0]] + [b for _, b in loops[loop]]
        out.append((pts[idx], loop))
    return out


# ---- camera and shading --------------------------------------------------------------------

def camera(elev, azim):
    """Rows: screen x, screen y, towards the viewer."""
    e, a = np.radians(elev), np.radians(azim)
    view = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    up = np.array([0.0, 0.0, 1.0])
    if abs(view @ up) > 0.99:
        up = np.array([0.0, 1.0, 0.0])
    x = np.cross(up, view)
    x /= np.linalg.norm(x)
    y = np.cross(view, x)
    return np.stack([x, y, view])


def normalise(v):
    lo, hi = v.min(axis=0), v.max(axis=0)
    return (v - (lo + hi) / 2) / (hi - lo).max()


def face_normals(v, faces):
    n = np.cross(v[faces[:, 1]] - v[faces[:, 0]], v[faces[:, 2]] - v[faces[:, 0]])
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)


def vertex_normals(v, faces):
    n = np.cross(v[faces[:, 1]] - v[faces[:, 0]], v[faces[:, 2]] - v[faces[:, 0]])
    vn = np.zeros_like(v)
    for i in range(3):
        np.add.at(vn, faces[:, i], n)
    return vn / np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-300)


def shade(normals_view):
    light = np.array([0.35, 0.45, 0.82])
    light /= np.linalg.norm(light)
    return 0.35 + 0.65 * np.abs(normals_view @ light)


def draw_sorted(ax, items):
    """items: list of (depth, kind, payload); payload is (polygon, rgb) or (segment, rgb, width).
    Draws back to front, batching consecutive items of one kind into one collection."""
    items.sort(key=lambda t: t[0])
    z = 0
    i = 0
    while i < len(items):
        kind = items[i][1]
        j = i
        while j < len(items) and items[j][1] == kind:
            j += 1
        batch = items[i:j]
        if kind == "poly":
            polys = [b[2][0] for b in batch]
            cols = [b[2][1] for b in batch]
            ax.add_collection(PolyCollection(polys, facecolors=cols, edgecolors=cols, linewidths=0.3,
                                             zorder=z, antialiased=True))
        else:
            segs = [b[2][0] for b in batch]
            cols = [b[2][1] for b in batch]
            ax.add_collection(LineCollection(segs, colors=cols, linewidths=batch[0][2][2], zorder=z,
                                             capstyle="round", joinstyle="round"))
        z += 1
        i = j


def new_axes(n_panels, size, titles):
    fig, axes = plt.subplots(1, n_panels, figsize=(size * n_panels, size), squeeze=False)
    for ax, t in zip(axes[0], titles):
        ax.set_aspect("equal")
        ax.axis("off")
        if t:
            ax.set_title(t, fontsize=10)
    return fig, axes[0]


def finish(fig, axes, out, dpi):
    for ax in axes:
        ax.autoscale_view()
        ax.margins(0.02)
    fig.tight_layout()
    fig.savefig(out, dpi=dpi)
    plt.close(fig)


def mesh_items(v, faces, R, colors):
    """Shaded, projected triangles as draw items; colors: F x 3 base colours."""
    p = v @ R.T
    s = shade(face_normals(v, faces) @ R.T)
    tri = p[faces]
    depth = tri[:, :, 2].mean(axis=1)
    rgb = np.clip(colors * s[:, None], 0, 1)
    return [(depth[f], "poly", (tri[f, :, :2], rgb[f])) for f in range(len(faces))]


# ---- commands ------------------------------------------------------------------------------

def cmd_loops(a):
    v, faces, _ = read_mesh(a.mesh)
    lo, hi = v.min(axis=0), v.max(axis=0)
    scale = (hi - lo).max()
    vn = vertex_normals(v, faces)
    loops = []  # (points, is_b, sheet list or None)
    if a.json:
        doc = json.load(open(a.json))
        comp = doc["components"][a.component]
        cycles = comp["cycles"]
        g = len(cycles) // 2
        for k, c in enumerate(cycles):
            if c and isinstance(c[0], list):  # [vertex, sheet] on a double
                idx = [x[0] for x in c]
                sheets = [x[1] for x in c]
            else:
                idx, sheets = c, None
            loops.append((v[idx] + 0.004 * scale * vn[idx], k >= g, sheets))
    else:
        polylines = read_cycles_ply(a.ply)
        g = len(polylines) // 2
        for pts, k in polylines:
            loops.append((pts, k >= g, None))
    vv = normalise(v)
    R = camera(a.elev, a.azim)
    base = np.tile(np.array([0.86, 0.84, 0.80]), (len(faces), 1))
    items = mesh_items(vv, faces, R, base)
    c0, sc = (lo + hi) / 2, scale
    red, blue = np.array([0.85, 0.1, 0.1]), np.array([0.1, 0.25, 0.9])
    for pts, is_b, sheets in loops:
        q = ((pts - c0) / sc) @ R.T
        for i in range(len(q) - 1):
            col = blue if is_b else red
            if sheets is not None and sheets[i] == 1 and sheets[i + 1] == 1:
                col = 0.5 * col + 0.5  # on the mirror sheet: drawn paler
            # a small bias towards the viewer so a loop wins against the faces it lies on
            items.append(((q[i, 2] + q[i + 1, 2]) / 2 + 0.002, "line", (q[i:i + 2, :2], col, a.width)))
    fig, axes = new_axes(1, a.size, [a.title])
    draw_sorted(axes[0], items)
    finish(fig, axes, a.out, a.dpi)


def subdivide(v, faces, uv, n):
    """Each triangle into n^2 sub-triangles with linearly interpolated positions and UVs."""
    bary = []
    for i in range(n):
        for j in range(n - i):
            bary.append(((i, j), (i + 1, j), (i, j + 1)))
            if i + j < n - 1:
                bary.append(((i + 1, j), (i + 1, j + 1), (i, j + 1)))
    W = np.zeros((len(bary), 3, 3))
    for t, tri in enumerate(bary):
        for c, (i, j) in enumerate(tri):
            W[t, c] = [(n - i - j) / n, i / n, j / n]
    P = v[faces]  # F x 3 x 3
    sub_p = np.einsum("tcw,fwx->ftcx", W, P).reshape(-1, 3, 3)
    sub_uv = np.einsum("tcw,fwx->ftcx", W, uv).reshape(-1, 3, 2)
    return sub_p, sub_uv


def checker_items(v, faces, uv, R, subdiv, dark):
    vv = normalise(v)
    # adaptive: faces whose UV triangle spans many checks get the full subdivision
    span = np.ptp(uv, axis=1).max(axis=1) * 2
    items = []
    for level in range(1, subdiv + 1):
        sel = (np.minimum(np.ceil(span * 2), subdiv).clip(1) == level) if level < subdiv else \
            (np.minimum(np.ceil(span * 2), subdiv).clip(1) >= level)
        if not sel.any():
            continue
        sp, suv = subdivide(vv, faces[sel], uv[sel], level) if level > 1 else (vv[faces[sel]], uv[sel])
        c = suv.mean(axis=1)
        odd = (np.floor(2 * c[:, 0]) + np.floor(2 * c[:, 1])) % 2 == 1
        base = np.where(odd[:, None], dark, np.array([0.97, 0.97, 0.95]))
        n = np.cross(sp[:, 1] - sp[:, 0], sp[:, 2] - sp[:, 0])
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
        s = shade(n @ R.T)
        q = sp @ R.T
        depth = q[:, :, 2].mean(axis=1)
        rgb = np.clip(base * s[:, None], 0, 1)
        items.extend((depth[k], "poly", (q[k, :, :2], rgb[k])) for k in range(len(q)))
    return items


DARK = [np.array(c) for c in ([0.75, 0.12, 0.12], [0.12, 0.3, 0.75], [0.1, 0.55, 0.2], [0.55, 0.2, 0.6],
                              [0.8, 0.5, 0.05], [0.1, 0.5, 0.55], [0.4, 0.4, 0.4])]


def cmd_checker(a):
    titles = a.titles.split("|") if a.titles else [""] * len(a.objs)
    fig, axes = new_axes(len(a.objs), a.size, titles)
    R = camera(a.elev, a.azim)
    for k, (path, ax) in enumerate(zip(a.objs, axes)):
        v, faces, uv = read_obj(path)
        if uv is None:
            sys.exit("render.py: no per-corner texture coordinates in " + path)
        draw_sorted(ax, checker_items(v, faces, uv, R, a.subdiv, DARK[k % len(DARK)]))
    finish(fig, axes, a.out, a.dpi)


def cmd_uvplot(a):
    v, faces, uv = read_obj(a.obj)
    fig, axes = new_axes(1, a.size, [a.title])
    c = uv.mean(axis=1)
    odd = (np.floor(2 * c[:, 0]) + np.floor(2 * c[:, 1])) % 2 == 1
    cols = np.where(odd[:, None], DARK[0], np.array([0.97, 0.97, 0.95]))
    axes[0].add_collection(PolyCollection(list(uv), facecolors=cols, edgecolors=(0, 0, 0, 0.15), linewidths=0.2))
    finish(fig, axes, a.out, a.dpi)


def cmd_checker_png(a):
    img = np.ones((256, 256, 3))
    img[:128, 128:] = 0.2
    img[128:, :128] = 0.2
    plt.imsave(a.out, img)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)

    def view(p):
        p.add_argument("--out", required=True)
        p.add_argument("--elev", type=float, default=20)
        p.add_argument("--azim", type=float, default=-60)
        p.add_argument("--size", type=float, default=5)
        p.add_argument("--dpi", type=int, default=110)
        p.add_argument("--title", default="")

    p = sub.add_parser("loops")
    p.add_argument("mesh")
    p.add_argument("--json")
    p.add_argument("--ply")
    p.add_argument("--component", type=int, default=0)
    p.add_argument("--width", type=float, default=2.5)
    view(p)
    p = sub.add_parser("checker")
    p.add_argument("objs", nargs="+")
    p.add_argument("--subdiv", type=int, default=3)
    p.add_argument("--titles", default="", help="panel titles separated by |")
    view(p)
    p = sub.add_parser("uvplot")
    p.add_argument("obj")
    view(p)
    p = sub.add_parser("checker-png")
    p.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.cmd == "loops" and not (a.json or a.ply):
        sys.exit("render.py loops: give --json PERIOD.json or --ply cycles.ply")
    {"loops": cmd_loops, "checker": cmd_checker, "uvplot": cmd_uvplot, "checker-png": cmd_checker_png}[a.cmd](a)


if __name__ == "__main__":
    main()
