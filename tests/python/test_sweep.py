"""The sweep command: threads and `mpirun -np 2` give byte-identical aggregates, --resume runs
only unfinished cases, a failing case is recorded (status column) and gives a non-zero exit,
and the example onset map runs (docs/trim_and_sweeps.md)."""
import csv
import json
import os
import shutil
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI = os.environ.get("STALLFLUTTER_CLI", os.path.join(ROOT, "build", "stallflutter"))
BASE = os.path.join(ROOT, "examples", "sweeps", "reference_run.yaml")


def sweep_file(tmp_path, body):
    p = tmp_path / "sweep.yaml"
    p.write_text(f"base: {BASE}\nset: [solution.max_revolutions=2, solution.min_revolutions=2]\n" + body)
    return str(p)


def run(*args, timeout=300):
    return subprocess.run(list(args), capture_output=True, text=True, timeout=timeout)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


GRID = "grid: {controls.theta75_deg: [12.2, 14.2, 15.2], flight.mu: [0.3, 0.4]}\n"


def test_mpi_aggregate_identical_to_threads(tmp_path):
    mpirun = shutil.which("mpirun")
    if mpirun is None:
        pytest.skip("mpirun not installed: the MPI path is not tested here")
    sw = sweep_file(tmp_path, GRID)
    threads, ranks = tmp_path / "threads", tmp_path / "mpi"
    p = run(CLI, "sweep", sw, "-o", str(threads), "-j", "2", "-q")
    assert p.returncode == 0, p.stderr
    thread_warnings = [ln for ln in p.stderr.splitlines() if ln.startswith("stallflutter: warning")]
    p = run(mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", CLI, "sweep", sw, "-o", str(ranks))
    assert p.returncode == 0, p.stdout + p.stderr
    if "built without MPI" in p.stderr:
        pytest.skip("stallflutter built without MPI")
    assert "(2 ranks)" in p.stderr, p.stderr  # both ranks took part
    assert (threads / "sweep.csv").read_bytes() == (ranks / "sweep.csv").read_bytes()
    assert len(rows(ranks / "sweep.csv")) == 6
    # The case warnings once, with every rank's cases counted (rank 0 reads the case folders):
    # the same lines as with threads; 2 revolutions leave all 6 cases unconverged.
    mpi_warnings = [ln for ln in p.stderr.splitlines() if ln.startswith("stallflutter: warning")]
    assert mpi_warnings == thread_warnings, p.stderr
    assert any(ln.startswith("stallflutter: warning (6 cases): not converged") for ln in mpi_warnings), p.stderr


def test_mpi_ranks_draw_cases_from_one_queue(tmp_path):
    """Under mpirun the ranks draw cases from a shared queue: with one slow case first (200
    revolutions against 2), the rank that drew it runs nothing else while the other runs the four
    fast ones (a round-robin share would give one rank the slow case and two fast ones)."""
    mpirun = shutil.which("mpirun")
    if mpirun is None:
        pytest.skip("mpirun not installed: the MPI path is not tested here")
    # Revolutions per case, not in the sweep's `set` (which would apply to every case after the
    # case's own values).
    slow = "{controls.theta75_deg: 12.2, solution.max_revolutions: 200, solution.min_revolutions: 200}"
    fast = "".join(f"  - {{controls.theta75_deg: {t}, solution.max_revolutions: 2, solution.min_revolutions: 2}}\n"
                   for t in (13.2, 14.2, 15.2, 16.2))
    sw = tmp_path / "sweep.yaml"
    sw.write_text(f"base: {BASE}\ncases:\n  - {slow}\n" + fast)
    sw = str(sw)
    out = tmp_path / "mpi"
    p = run(mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", CLI, "sweep", sw, "-o", str(out))
    assert p.returncode == 0, p.stdout + p.stderr
    if "built without MPI" in p.stderr:
        pytest.skip("stallflutter built without MPI")
    counts = sorted(int(line.split(" ran ")[1].split()[0]) for line in p.stderr.splitlines() if " ran " in line)
    assert counts == [1, 4], p.stderr
    assert [r["status"] for r in rows(out / "sweep.csv")] == ["ok"] * 5


def test_resume_runs_only_unfinished_cases(tmp_path):
    sw = sweep_file(tmp_path, GRID)
    out = tmp_path / "out"
    assert run(CLI, "sweep", sw, "-o", str(out), "-j", "2").returncode == 0
    first = {r["case_id"]: r for r in rows(out / "sweep.csv")}
    victim = sorted(first)[1]
    shutil.rmtree(out / victim)
    stamps = {c: os.stat(out / c / "summary.json").st_mtime_ns for c in first if c != victim}
    p = run(CLI, "sweep", sw, "-o", str(out), "--resume", "-j", "2")
    assert p.returncode == 0, p.stderr
    assert "ran 1 cases (5 skipped" in p.stderr, p.stderr
    for c, t in stamps.items():
        assert os.stat(out / c / "summary.json").st_mtime_ns == t, c
    again = {r["case_id"]: r for r in rows(out / "sweep.csv")}
    assert again.keys() == first.keys()
    # The recomputed case is deterministic: the same metrics as before.
    assert again[victim]["CT_over_sigma"] == first[victim]["CT_over_sigma"]


def test_failing_case_recorded_nonzero_exit(tmp_path):
    sw = sweep_file(tmp_path, "cases:\n  - {controls.theta75_deg: 12.2}\n  - {flight.mu: -3}\n")
    out = tmp_path / "out"
    p = run(CLI, "sweep", sw, "-o", str(out), "-q")
    assert p.returncode != 0
    r = rows(out / "sweep.csv")
    assert [x["status"] for x in r] == ["ok", "error"]
    assert r[1]["message"]
    case = json.loads((out / r[1]["case_id"] / "case.json").read_text())
    assert case["status"] == "error"


def test_onset_map_example(tmp_path):
    # The example itself: coarse enough to run in a few seconds (15 trimmed cases).
    sw = os.path.join(ROOT, "examples", "sweeps", "onset_map.yaml")
    out = tmp_path / "onset"
    p = run(CLI, "sweep", sw, "-o", str(out), "-j", "2", "-q")
    assert p.returncode == 0, p.stderr
    r = rows(out / "sweep.csv")
    assert len(r) == 15
    for x in r:
        assert x["status"] == "ok", x["message"]
        assert x["trim_converged"] == "true"
        assert abs(float(x["trim_beta1c_deg"])) <= 0.05 and abs(float(x["trim_beta1s_deg"])) <= 0.05
        assert float(x["self_excited_half_ptp"]) >= 0
    # Lift grows with collective at every advance ratio.
    for mu in ("0.35", "0.4", "0.45"):
        cl = [float(x["CL_over_sigma"]) for x in r if x["flight.mu"] == mu]
        assert cl == sorted(cl), (mu, cl)
