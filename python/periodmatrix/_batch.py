"""Batch runs over a collection of mesh files on Dask, and identification across the results.

Output (JSON Lines, one line per component of each input, written by the driver only):
    {"input": PATH, "component": i, "components": n, ...the CLI's component object...}
    {"input": PATH, "component": i or null, "components": n, "error": {"code", "message", "element"}}
"component" is null when the whole input failed (a reader or validation error: no component).
Each input's lines are appended in one write(2) on an O_APPEND descriptor and fsync'ed, so a line
is never written twice or in part by a completed write; a run killed in the middle of a write
leaves a last line without its newline, which the next run cuts off and redoes. An input is
complete when it has an error line with component null or lines for components 0..n-1; a
restarted run skips complete inputs and writes only the missing components of the others.
"""

import csv
import fcntl
import json
import os
import sys
import time

_OPTION_NAMES = ("precision", "method", "solver", "intrinsic_delaunay", "double_open", "cycles", "verify", "certify")


def _error_line(path, component, components, code, message, element=""):
    return {"input": path, "component": component, "components": components,
            "error": {"code": code, "message": message, "element": element}}


def analyze_lines(path, options):
    """The output lines (dicts) of one input; runs on a worker. Never raises for a bad mesh."""
    import periodmatrix
    from periodmatrix import _core

    kwargs = {k: options[k] for k in _OPTION_NAMES if k in options}
    try:
        opts = periodmatrix._options(kwargs.get("precision", "double"), kwargs.get("method", "energy"),
                                     kwargs.get("solver", "auto"), kwargs.get("intrinsic_delaunay", False),
                                     kwargs.get("double_open", True), kwargs.get("cycles"),
                                     kwargs.get("verify", False), kwargs.get("certify", False),
                                     threads=options.get("threads", 1))
        surfaces = periodmatrix._load(path, False, kwargs.get("cycles"))
    except periodmatrix.Error as err:
        return [_error_line(path, None, 0, err.code, str(err), err.element)]
    lines = []
    for i, surface in enumerate(surfaces):
        try:
            doc = json.loads(_core.analyze(surface, opts).to_json())
            line = {"input": path, "component": i, "components": len(surfaces)}
            line.update(doc)
            lines.append(line)
        except periodmatrix.Error as err:
            lines.append(_error_line(path, i, len(surfaces), err.code, str(err), err.element))
    return lines


def _run_task(path, options):
    """Dask task: the lines of one input as JSON text (one per line, no newline)."""
    return [json.dumps(line, separators=(",", ":")) for line in analyze_lines(path, options)]


def scan_output(out):
    """(complete inputs, components already written per input) of an output file; a torn last
    line (no newline) is cut off the file. Unreadable lines are ignored (their input is redone)."""
    written = {}
    expected = {}
    complete = set()
    if not os.path.exists(out):
        return complete, written
    with open(out, "rb+") as f:
        data = f.read()
        end = data.rfind(b"\n") + 1
        if end != len(data):
            f.truncate(end)
            f.flush()
            os.fsync(f.fileno())
    for raw in data[:end].split(b"\n"):
        if not raw.strip():
            continue
        try:
            line = json.loads(raw)
            path, comp = line["input"], line["component"]
        except (ValueError, KeyError, TypeError):
            continue
        if comp is None:
            complete.add(path)
            continue
        written.setdefault(path, set()).add(comp)
        expected[path] = line.get("components", 1)
    for path, comps in written.items():
        if comps >= set(range(expected[path])):
            complete.add(path)
    return complete, written


def _write_all(fd, data):
    view = memoryview(data)
    while view:
        n = os.write(fd, view)
        view = view[n:]
    os.fsync(fd)


def _read_list(inputs):
    if isinstance(inputs, (str, os.PathLike)):
        with open(inputs, encoding="utf-8") as f:
            return [line.strip() for line in f if line.strip() and not line.lstrip().startswith("#")]
    return [os.fsdecode(os.fspath(p)) for p in inputs]


class BatchSummary:
    """What a batch run did: inputs given, skipped (already complete), run, lines written, errors."""

    def __init__(self, total, skipped):
        self.total, self.skipped, self.run, self.lines, self.errors, self.seconds = total, skipped, 0, 0, 0, 0.0

    def __repr__(self):
        return (f"BatchSummary(total={self.total}, skipped={self.skipped}, run={self.run}, lines={self.lines}, "
                f"errors={self.errors}, seconds={self.seconds:.2f})")


def _local_client(workers):
    import logging

    from distributed import Client, LocalCluster

    env = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "PM_THREADS": "1"}
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=logging.ERROR, env=env)
    return Client(cluster), cluster


def run(inputs, out, *, client=None, scheduler=None, workers=None, retries=2, progress=True, **analyze_options):
    """Analyses every path of ``inputs`` (a list, or a file with one path per line) on Dask and
    appends one JSON line per component to ``out`` (see the module doc). client: an existing
    distributed.Client; scheduler: the address of a running scheduler; otherwise a LocalCluster
    of ``workers`` processes (default 2) with one thread each and OPENBLAS_NUM_THREADS=1.
    retries: Dask retries of a task whose worker raised. progress: True for one line per
    finished input on stderr, False for silence, or a callable(done, total, path, lines).
    analyze_options: those of periodmatrix.analyze. Returns a BatchSummary."""
    from distributed import as_completed

    unknown = set(analyze_options) - set(_OPTION_NAMES)
    if unknown:
        raise TypeError(f"batch() got an unexpected keyword argument {sorted(unknown)[0]!r}")
    started = time.monotonic()
    paths = list(dict.fromkeys(_read_list(inputs)))
    out = os.fspath(out)
    fd = os.open(out, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    own = []
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            from ._errors import make_error
            raise make_error("io", 3, "another batch run is writing this output file", out)
        complete, written = scan_output(out)
        todo = [p for p in paths if p not in complete]
        summary = BatchSummary(len(paths), len(paths) - len(todo))
        if not todo:
            return summary
        if client is None:
            if scheduler is not None:
                from distributed import Client
                client = Client(scheduler)
                own.append(client)
            else:
                client, cluster = _local_client(workers or 2)
                own += [client, cluster]
        options = dict(analyze_options, threads=1)
        futures = client.map(_run_task, todo, options=options, retries=retries, pure=False)
        path_of = {f.key: p for f, p in zip(futures, todo)}
        done = 0
        for future in as_completed(futures):
            path = path_of[future.key]
            try:
                lines = future.result()
            except Exception as exc:  # the task failed on every try (e.g. it killed its workers)
                lines = [json.dumps(_error_line(path, None, 0, "worker_failed", f"{type(exc).__name__}: {exc}"),
                                    separators=(",", ":"))]
            have = written.get(path, set())
            parsed = [(text, json.loads(text)) for text in lines]
            fresh = [text for text, line in parsed if line["component"] not in have]
            failed = sum("error" in line for text, line in parsed if line["component"] not in have)
            if fresh:
                _write_all(fd, "".join(text + "\n" for text in fresh).encode("utf-8"))
            done += 1
            summary.run += 1
            summary.lines += len(fresh)
            summary.errors += failed
            if callable(progress):
                progress(done, len(todo), path, fresh)
            elif progress:
                status = f"{failed} error(s)" if failed else "ok"
                print(f"periodmatrix batch: [{done}/{len(todo)}] {path}: {len(fresh)} line(s), {status}",
                      file=sys.stderr, flush=True)
        summary.seconds = time.monotonic() - started
        return summary
    finally:
        for thing in own:
            thing.close()
        os.close(fd)


# ---- identification ----------------------------------------------------------------------------

class Identification:
    """Pairwise distances among successful results of equal genus (genus of the period matrix,
    i.e. of the double for open surfaces).

    labels: "input#component" of each result used; genus[label]; distances: dict genus ->
    (labels, numpy matrix of d, inf where no candidate lay within the search radius);
    pairs: list of dict rows of the CSV (input_a, component_a, input_b, component_b, genus,
    distance, distance_is_lower_bound, equivalent, mirror); equivalent: the pairs with
    equivalent True."""

    def __init__(self):
        self.labels, self.genus, self.distances, self.pairs = [], {}, {}, []

    @property
    def equivalent(self):
        return [p for p in self.pairs if p["equivalent"]]


def _read_results(results):
    if isinstance(results, (str, os.PathLike)):
        lines = []
        with open(results, "rb") as f:
            for raw in f.read().split(b"\n"):
                try:
                    lines.append(json.loads(raw))
                except ValueError:
                    continue  # blank or torn line
        return lines
    return list(results)


def identify(results, out=None, *, tol=1e-3):
    """The seed's surface identification over a collection: for every two successful results of
    equal genus, the Sp(2g, Z)-invariant distance of their period matrices (compare()), and the
    pairs equivalent within tol. results: a batch output file or an iterable of its line dicts;
    out: a CSV file to write (one row per pair). Returns an Identification."""
    import numpy as np

    from . import _core

    entries = []
    seen = set()
    for line in _read_results(results):
        if not isinstance(line, dict) or "error" in line or "period_matrix" not in line:
            continue
        pm = line["period_matrix"]
        g = len(pm.get("re", []))
        key = (line.get("input"), line.get("component"))
        if g == 0 or key in seen:
            continue
        seen.add(key)
        entries.append((key, g, pm["re"], pm["im"]))
    entries.sort(key=lambda e: (str(e[0][0]), e[0][1]))  # deterministic whatever the completion order
    ident = Identification()
    ident.labels = [f"{k[0]}#{k[1]}" for k, _, _, _ in entries]
    for (k, g, _, _), label in zip(entries, ident.labels):
        ident.genus[label] = g
    for g in sorted({e[1] for e in entries}):
        group = [(i, e) for i, e in enumerate(entries) if e[1] == g]
        n = len(group)
        d = np.zeros((n, n))
        for a in range(n):
            for b in range(a + 1, n):
                (ia, ea), (ib, eb) = group[a], group[b]
                r = _core.compare_text(ea[2], ea[3], eb[2], eb[3], repr(float(tol)))
                dist = float("inf") if r["distance_is_lower_bound"] else float(r["distance"])
                d[a, b] = d[b, a] = dist
                ident.pairs.append({
                    "input_a": ea[0][0], "component_a": ea[0][1], "input_b": eb[0][0], "component_b": eb[0][1],
                    "genus": g, "distance": float(r["distance"]),
                    "distance_is_lower_bound": bool(r["distance_is_lower_bound"]),
                    "equivalent": bool(r["equivalent"]), "mirror": bool(r["mirror"])})
        ident.distances[g] = ([ident.labels[i] for i, _ in group], d)
    if out is not None:
        fields = ["input_a", "component_a", "input_b", "component_b", "genus", "distance",
                  "distance_is_lower_bound", "equivalent", "mirror"]
        with open(out, "w", newline="", encoding="utf-8") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            for row in ident.pairs:
                w.writerow({**row, "distance": repr(row["distance"])})
    return ident
