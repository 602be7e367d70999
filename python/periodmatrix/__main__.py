"""python3 -m periodmatrix batch LIST_FILE --out results.jsonl [options]
python3 -m periodmatrix identify results.jsonl --out distances.csv [--tol T]"""

import argparse
import sys

from . import Error
from . import _batch


def _precision(text):
    return int(text) if text.isdigit() else text


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m periodmatrix", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    b = sub.add_parser("batch", help="analyse every mesh of LIST_FILE (one path per line) on Dask")
    b.add_argument("list_file")
    b.add_argument("--out", required=True, help="JSON Lines output (appended; complete inputs are skipped)")
    b.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    b.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    b.add_argument("--retries", type=int, default=2, help="Dask retries of a failed task (default 2)")
    b.add_argument("--precision", type=_precision, default="double")
    b.add_argument("--method", default="energy")
    b.add_argument("--solver", default="auto")
    b.add_argument("--intrinsic-delaunay", action="store_true")
    b.add_argument("--no-double", action="store_true", help="fail on open surfaces instead of doubling them")
    b.add_argument("--verify", action="store_true")
    b.add_argument("--certify", action="store_true")
    b.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    i = sub.add_parser("identify", help="pairwise Sp(2g,Z)-invariant distances among batch results")
    i.add_argument("results")
    i.add_argument("--out", required=True, help="CSV file, one row per pair of results of equal genus")
    i.add_argument("--tol", type=float, default=1e-3, help="distance below which a pair is equivalent (1e-3)")
    args = parser.parse_args(argv)
    try:
        if args.command == "batch":
            summary = _batch.run(args.list_file, args.out, scheduler=args.scheduler, workers=args.workers,
                                 retries=args.retries, progress=not args.quiet, precision=args.precision,
                                 method=args.method, solver=args.solver, intrinsic_delaunay=args.intrinsic_delaunay,
                                 double_open=not args.no_double, verify=args.verify, certify=args.certify)
            if not args.quiet:
                print(f"periodmatrix batch: {summary.run} input(s) run, {summary.skipped} already complete, "
                      f"{summary.lines} line(s) written, {summary.errors} error line(s), "
                      f"{summary.seconds:.1f} s", file=sys.stderr)
        else:
            ident = _batch.identify(args.results, args.out, tol=args.tol)
            for p in ident.equivalent:
                kind = "mirror-equivalent" if p["mirror"] else "equivalent"
                print(f"{kind}: {p['input_a']}#{p['component_a']} {p['input_b']}#{p['component_b']} "
                      f"(genus {p['genus']}, distance {p['distance']:.3g})")
            print(f"periodmatrix identify: {len(ident.labels)} result(s), {len(ident.pairs)} pair(s), "
                  f"{len(ident.equivalent)} equivalent within {args.tol:g}", file=sys.stderr)
    except Error as err:
        print(f"periodmatrix: error: {err}", file=sys.stderr)
        return err.exit_status
    except OSError as err:
        print(f"periodmatrix: error: io: {err}", file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main())
