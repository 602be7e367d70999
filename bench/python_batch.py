#!/usr/bin/env python3
"""Throughput of `periodmatrix.batch` on a LocalCluster: meshes per minute for 1 and 2 workers.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py [--count 40] [--resolution 6]

Generates COUNT embedded genus-2 surfaces (genus_surface, resolution R, perturbed copies so that
every input is distinct) with build/bin/periodmatrix generate, then times batch() end to end
(cluster start-up excluded, output writing included) for 1 and 2 worker processes of one thread
each (OPENBLAS_NUM_THREADS=1). Prints one Markdown table row per worker count.
"""
import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import periodmatrix
from periodmatrix import _batch


def write_off(path, V, F):
    with open(path, "w") as f:
        f.write(f"OFF\n{len(V)} {len(F)} 0\n")
        for v in V:
            f.write(f"{v[0]!r} {v[1]!r} {v[2]!r}\n")
        for t in F:
            f.write(f"3 {t[0]} {t[1]} {t[2]}\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=40)
    ap.add_argument("--resolution", type=int, default=6)
    ap.add_argument("--workers", default="1,2")
    ap.add_argument("--precision", default="double")
    args = ap.parse_args()
    V, F = periodmatrix.generate("genus", genus=2, resolution=args.resolution)
    rng = np.random.default_rng(1)
    with tempfile.TemporaryDirectory() as d:
        paths = []
        for k in range(args.count):
            p = os.path.join(d, f"m{k}.off")
            write_off(p, V + 1e-3 * rng.standard_normal(V.shape), F)
            paths.append(p)
        print(f"{args.count} genus-2 meshes, {len(F)} faces each, precision {args.precision}", file=sys.stderr)
        print("| workers | meshes | faces each | wall (s) | meshes / minute |")
        print("|---|---|---|---|---|")
        for w in map(int, args.workers.split(",")):
            client, cluster = _batch._local_client(w)
            try:
                client.wait_for_workers(w)
                out = os.path.join(d, f"out{w}.jsonl")
                t = time.monotonic()
                s = periodmatrix.batch(paths, out, client=client, progress=False, precision=args.precision)
                wall = time.monotonic() - t
                assert s.run == args.count and s.errors == 0
            finally:
                client.close()
                cluster.close()
            print(f"| {w} | {args.count} | {len(F)} | {wall:.2f} | {60 * args.count / wall:.0f} |", flush=True)


if __name__ == "__main__":
    main()
