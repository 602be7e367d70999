"""Batch runs on Dask: a LocalCluster of 2 workers over generated meshes (two broken), a worker
killed mid-run, a restart from a partial output with a torn last line, identification."""
import csv
import json
import os
import signal
import subprocess
import sys

import pytest

import periodmatrix
from conftest import DATA, run_cli

distributed = pytest.importorskip("distributed")

TAUS = [("0.3", "1.7"), ("1.3", "1.7"), ("0.1", "1.2"), ("0", "2"), ("1/4", "1.5")]


@pytest.fixture(scope="module")
def collection(tmp_path_factory):
    """10 inputs: 5 flat tori (two of them the same surface: tau and tau + 1), 2 embedded tori,
    1 genus-2 surface, 2 broken (non-manifold, missing)."""
    d = tmp_path_factory.mktemp("collection")
    paths = []
    for k, (re, im) in enumerate(TAUS):
        p = d / f"flat{k}.pmi"
        run_cli("generate", "flat-torus", "--tau-re", re, "--tau-im", im, "--n", 6, "--m", 5, "--jitter", 0.05,
                "--seed", k + 1, "-o", p)
        paths.append(str(p))
    for k, n in enumerate((12, 16)):
        p = d / f"torus{k}.off"
        run_cli("generate", "torus", "--n", n, "--m", n // 2, "-o", p)
        paths.append(str(p))
    p = d / "genus2.obj"
    run_cli("generate", "genus", "--genus", 2, "--resolution", 6, "-o", p)
    paths.append(str(p))
    paths.append(str(DATA / "broken" / "non_manifold_edge.off"))
    paths.append(str(d / "missing.off"))
    listing = d / "list.txt"
    listing.write_text("".join(p + "\n" for p in paths))
    return paths, listing


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                       env={"OPENBLAS_NUM_THREADS": "1"})
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def read_lines(out):
    data = open(out, "rb").read()
    assert data.endswith(b"\n")
    return [json.loads(line) for line in data.splitlines()]


def check_complete(out, paths):
    lines = read_lines(out)
    keys = [(l["input"], l["component"]) for l in lines]
    assert len(keys) == len(set(keys)), "a line written twice"
    assert sorted({l["input"] for l in lines}) == sorted(paths)
    by = {l["input"]: l for l in lines}
    assert by[paths[-2]]["error"]["code"] == "non_manifold_edge"
    assert by[paths[-1]]["error"]["code"] == "io" and by[paths[-1]]["component"] is None
    for p in paths[:-2]:
        assert "error" not in by[p] and by[p]["components"] == 1
    return by


def test_cli_batch_on_a_local_cluster_and_identify(collection, tmp_path):
    paths, listing = collection
    out = tmp_path / "results.jsonl"
    env = dict(os.environ)
    p = subprocess.run([sys.executable, "-m", "periodmatrix", "batch", str(listing), "--out", str(out), "--workers",
                        "2"], capture_output=True, text=True, timeout=240, env=env)
    assert p.returncode == 0, p.stderr
    assert p.stderr.count("periodmatrix batch: [") == len(paths)  # progress, one line per input
    by = check_complete(out, paths)
    # Same digits as an in-process analysis (and so as the CLI).
    [a] = periodmatrix.analyze(paths[0])
    assert by[paths[0]]["period_matrix"] == a.omega_decimal
    assert by[paths[-3]]["genus"] == 2
    # Identification: tau and tau + 1 are the same torus; the others are not.
    csv_path = tmp_path / "d.csv"
    q = subprocess.run([sys.executable, "-m", "periodmatrix", "identify", str(out), "--out", str(csv_path),
                        "--tol", "1e-9"], capture_output=True, text=True, timeout=120, env=env)
    assert q.returncode == 0, q.stderr
    rows = list(csv.DictReader(open(csv_path)))
    genus1 = 7
    assert len(rows) == genus1 * (genus1 - 1) // 2  # the genus-2 result has no partner
    eq = {frozenset((r["input_a"], r["input_b"])) for r in rows if r["equivalent"] == "True"}
    assert frozenset((paths[0], paths[1])) in eq
    assert frozenset((paths[5], paths[6])) not in eq  # different resolutions differ by more than 1e-9
    assert len([e for e in eq if e <= set(paths[:5])]) == 1
    ident = periodmatrix.identify(out, tol=1e-9)
    labels, D = ident.distances[1]
    i, j = labels.index(paths[0] + "#0"), labels.index(paths[1] + "#0")
    assert D[i, j] < 1e-9 and D[i, j] == D[j, i]
    # Distance is Sp(2g,Z)-invariant: the same as compare() of the two analyses
    [b] = periodmatrix.analyze(paths[1])
    assert abs(periodmatrix.compare(a, b).distance - D[i, j]) <= 1e-15


def test_worker_killed_mid_run(collection, client, tmp_path):
    paths, _ = collection
    inputs = paths * 1
    out = tmp_path / "killed.jsonl"
    killed = []

    def kill_one(done, total, path, lines):
        if killed:
            return
        processing = {w: tasks for w, tasks in client.processing().items() if tasks}
        if not processing:
            return
        worker = sorted(processing)[0]
        pid = client.run(os.getpid, workers=[worker])[worker]
        os.kill(pid, signal.SIGKILL)
        killed.append(pid)

    # slow enough that tasks are still running when the first result arrives
    summary = periodmatrix.batch(inputs, out, client=client, progress=kill_one, precision=160)
    assert killed, "no worker was processing when the first result came back"
    assert summary.run == len(paths)
    check_complete(out, paths)


def test_restart_from_partial_output_with_torn_line(collection, client, tmp_path):
    paths, listing = collection
    out = tmp_path / "partial.jsonl"
    first = periodmatrix.batch(paths[:4], out, client=client, progress=False)
    assert first.run == 4
    before = open(out, "rb").read()
    # a torn last line: half of the line another run was writing when it died
    other = tmp_path / "other.jsonl"
    periodmatrix.batch(paths[4:5], other, client=client, progress=False)
    torn = open(other, "rb").read()
    with open(out, "ab") as f:
        f.write(torn[: len(torn) // 2])
    seen = []
    second = periodmatrix.batch(listing, out, client=client, progress=lambda d, t, p, l: seen.append(p))
    assert second.skipped == 4 and second.run == len(paths) - 4
    assert sorted(seen) == sorted(paths[4:])  # the torn input is redone, complete ones are not
    data = open(out, "rb").read()
    assert data.startswith(before)  # complete lines untouched
    by = check_complete(out, paths)
    assert json.loads(torn)["period_matrix"] == by[paths[4]]["period_matrix"]
    third = periodmatrix.batch(listing, out, client=client, progress=False)
    assert third.run == 0 and open(out, "rb").read() == data


def test_cli_batch_on_an_existing_scheduler(collection, client, tmp_path):
    paths, listing = collection
    out = tmp_path / "sched.jsonl"
    p = subprocess.run([sys.executable, "-m", "periodmatrix", "batch", str(listing), "--out", str(out),
                        "--scheduler", client.scheduler.address, "--quiet"], capture_output=True, text=True,
                       timeout=240)
    assert p.returncode == 0, p.stderr
    assert p.stderr == ""  # --quiet
    by = check_complete(out, paths)
    [a] = periodmatrix.analyze(paths[2])
    assert by[paths[2]]["period_matrix"] == a.omega_decimal
