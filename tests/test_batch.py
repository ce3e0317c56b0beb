"""Batches on Dask (minkowski_exact.jobs, minkowski_exact.batch, ``minkowski-exact batch``).

Every successful result must be exactly the single-process CLI's JSON for the same job;
failures carry the CLI's exit codes; an interrupted batch resumes without recomputing what
it wrote; a worker killed during a job loses no job.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import dask
import pytest
from distributed import Client, LocalCluster

from minkowski_exact.batch import ALLOWED_FAILURES, run_batch
from minkowski_exact.cli import main
from minkowski_exact.jobs import Job, JobError, read_jobs, run_job
from tests.cases import CIRCLE, HALF_CIRCLE, STAR_ARGS, STAR_B, STAR_WINDOW

#: ellipse(2, 1) ⊕ a non-convex trigonometric curve of degree 3: about 20 s to its points.
SLOW_A = "2*cos(t), sin(t)"
SLOWER_B = "cos(t) + 1/10*cos(3*t), sin(t) - 1/10*sin(3*t)"

EIGHT_JOBS = [
    {"id": "circles", "a": CIRCLE, "b": HALF_CIRCLE, "compute": ["points", "graph", "degrees"]},
    {"id": "star", "a": CIRCLE, "b": STAR_B, "window": list(STAR_WINDOW),
     "compute": ["points", "graph"]},
    {"id": "bad-spec", "a": "cos(t), sin(", "b": STAR_B},
    {"id": "equal-circles", "a": CIRCLE, "b": CIRCLE},  # paper Example 2: non-generic
    # about 20 s of work under a limit of 0.01 s: no machine finishes it in time
    {"id": "time-limit", "a": SLOW_A, "b": SLOWER_B, "compute": ["graph"], "timeout": 0.01},
    {"id": "offset", "op": "offset", "a": "t, t**2", "distance": "1",
     "window": ["-2", "2", "-3/2", "3"], "compute": ["points", "graph"]},
    {"id": "product", "op": "product", "a": CIRCLE, "b": "2 + cos(t)/2, sin(t)/2",
     "compute": ["points", "graph"]},
    {"a": CIRCLE, "b": "1/3*cos(t), 1/2*sin(t)", "compute": ["points"], "digits": 8},
]


def _write(path: Path, jobs: list[dict]) -> Path:
    path.write_text("".join(json.dumps(job) + "\n" for job in jobs))
    return path


def _records(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def _cli_json(capsys, argv: list[str]) -> object:
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def _cli_argv(job: Job, command: str) -> list[str]:
    """The single-process command line that prints ``command``'s JSON for a job."""
    window = [] if job.window is None else ["--window", *job.window]
    digits = ["--json", "--digits", str(job.digits)]
    if job.op == "offset":
        assert job.distance is not None
        if command == "graph":
            return ["offset", job.a, job.distance, *window, *digits]
        return ["points", job.a, f"{job.distance}*cos(t), {job.distance}*sin(t)", *window,
                *digits]
    assert job.b is not None
    product = ["--product"] if job.op == "product" else []
    return [command, job.a, job.b, *window, *product, *digits]


@pytest.fixture(scope="module")
def eight_results(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("batch")
    jobs = _write(tmp / "jobs.jsonl", EIGHT_JOBS)
    summary = run_batch(jobs, tmp / "results.jsonl", workers=2)
    return read_jobs(jobs.read_text().splitlines()), summary, _records(tmp / "results.jsonl")


def test_local_cluster_of_two_workers_runs_eight_jobs(eight_results):
    jobs, summary, records = eight_results
    assert [r["id"] for r in records] == [job.id for job in jobs]  # job order, once each
    assert summary.records == records and summary.skipped == 0
    errors = {r["id"]: (r["error"]["type"], r["error"]["exit_code"])
              for r in records if r["status"] == "error"}
    assert errors == {"bad-spec": ("CurveSpecError", 2),
                      "equal-circles": ("NonGenericError", 4),
                      "time-limit": ("TimeLimitError", 2)}
    assert all(r["worker"].startswith("tcp://") for r in records)  # on the Dask workers
    assert all(r["timings"]["total"] >= 0 for r in records)


def test_batch_results_equal_the_cli_json(eight_results, capsys):
    jobs, _, records = eight_results
    compared = 0
    for job, record in zip(jobs, records, strict=True):
        if record["status"] != "ok":
            continue
        for stage in ("points", "graph"):
            if stage in job.compute:
                assert record["result"][stage] == _cli_json(capsys, _cli_argv(job, stage))
                compared += 1
        if "degrees" in job.compute:
            faces = _cli_json(capsys, _cli_argv(job, "graph"))["faces"]
            assert record["result"]["degrees"] == faces
            assert [f["degree"] for f in faces] == [0, 2, 0, 0]  # paper Example 2's annulus
    assert compared == 9


def test_failed_jobs_carry_the_cli_exit_codes(eight_results, capsys):
    jobs, _, records = eight_results
    by_id = {job.id: job for job in jobs}
    for record in records:
        if record["status"] == "error" and record["id"] != "time-limit":
            job = by_id[record["id"]]
            assert main(_cli_argv(job, "points")) == record["error"]["exit_code"]
            assert record["error"]["message"] in capsys.readouterr().err


def test_a_job_without_id_gets_a_hash_of_its_content():
    one = Job.from_json({"a": CIRCLE, "b": HALF_CIRCLE})
    again = Job.from_json({"b": HALF_CIRCLE, "a": CIRCLE, "op": "sum"})
    other = Job.from_json({"a": CIRCLE, "b": HALF_CIRCLE, "compute": ["graph"]})
    assert one.id == again.id != other.id and one.id.startswith("job-")


@pytest.mark.parametrize(("line", "message"), [
    ('{"a": "t, t"', "not JSON"),
    ('["t, t"]', "a job is a JSON object"),
    ('{"a": "t, t", "b": "t, t**2", "op": "quotient"}', "op must be one of"),
    ('{"a": "t, t", "b": "t, t**2", "compute": ["everything"]}', "compute is a non-empty"),
    ('{"a": "t, t", "distance": "1"}', "'distance' is for op 'offset' only"),
    ('{"a": "t, t", "b": "t, t**2", "colour": "red"}', "unknown field"),
    ('{"a": "t, t", "b": "t, t**2", "timeout": -1}', "'timeout' must be a positive"),
    ('{"a": "t, t", "b": "t, t**2", "prec_cap": 10}', "'prec_cap' must be an integer >= 64"),
    ('{"a": "t, t", "b": "t, t**2", "window": [1, 0, 0, 1]}', "empty window"),
    ('{"a": "t, t", "b": "t, t**2", "window": [true, 1, 0, 1]}', "window is null or four"),
])
def test_bad_job_lines_are_refused_with_their_line_number(line, message):
    with pytest.raises(JobError, match=message) as caught:
        read_jobs(["# comment", line], "jobs.jsonl")
    assert str(caught.value).startswith("jobs.jsonl:2:")


def test_duplicate_ids_are_refused():
    line = json.dumps({"id": "a", "a": CIRCLE, "b": HALF_CIRCLE})
    with pytest.raises(JobError, match="id 'a' is used again"):
        read_jobs([line, line])


def test_cli_batch_bad_jobs_file_exits_2(tmp_path, capsys):
    (tmp_path / "jobs.jsonl").write_text('{"a": 1}\n')
    assert main(["batch", str(tmp_path / "jobs.jsonl"), "--out", str(tmp_path / "r")]) == 2
    assert "jobs.jsonl:1: 'a' must be a curve spec" in capsys.readouterr().err
    assert main(["batch", str(tmp_path / "missing.jsonl"), "--out", str(tmp_path / "r")]) == 2
    assert "cannot read the jobs file" in capsys.readouterr().err


def test_cli_batch_without_dask_names_the_extra(tmp_path, capsys, monkeypatch):
    _write(tmp_path / "jobs.jsonl", EIGHT_JOBS[:1])
    earlier = tmp_path / "r"
    earlier.write_text('{"id": "x"}\n')
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed fails
    assert main(["batch", str(tmp_path / "jobs.jsonl"), "--out", str(earlier)]) == 2
    err = capsys.readouterr().err
    assert "Dask" in err and "minkowski_exact[batch]" in err
    assert earlier.read_text() == '{"id": "x"}\n'  # regression: it was emptied first


def test_run_job_records_a_bug_without_stopping(monkeypatch):
    def broken(*args, **kwargs):
        raise ZeroDivisionError("boom")

    monkeypatch.setattr("minkowski_exact.jobs._compute", broken)
    record = run_job(Job.from_json({"id": "x", "a": CIRCLE, "b": HALF_CIRCLE}))
    assert record["status"] == "error"
    assert record["error"] == {"type": "ZeroDivisionError", "exit_code": 1,
                               "message": "internal error: boom"}


def _wait_for(predicate, seconds: float, what: str) -> None:
    deadline = time.monotonic() + seconds
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.05)


#: Run in a process of its own: a batch of JOBS into OUT on a local cluster of two worker
#: threads, whose job "held" waits (after touching GATE) until the process is killed.
_HELD_BATCH = """
import sys, threading
from distributed import Client, LocalCluster
import minkowski_exact.batch as batch

jobs, out, gate = sys.argv[1:]
real_run_job = batch.run_job

def run_job(job):
    if job.id == "held":
        open(gate, "w").close()
        threading.Event().wait()  # until the process is killed
    return real_run_job(job)

batch.run_job = run_job
with LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                  dashboard_address=None) as cluster, Client(cluster) as client:
    batch.run_batch(jobs, out, client=client)
"""


def test_resume_after_the_batch_process_is_killed(tmp_path):
    # The batch process (and its local cluster) is killed once the first two results are
    # written while the third job is running, held there by the test (an event, not a
    # race: earlier versions gave it ~20 s of work and a time limit, and on a slow machine
    # it ran out before the first two were written); the resumed batch computes only it.
    first_two = [{"id": "first", "a": CIRCLE, "b": HALF_CIRCLE},
                 {"id": "second", "a": CIRCLE, "b": "1/3*cos(t), 1/2*sin(t)"}]
    held = {"id": "held", "a": CIRCLE, "b": "1/6*cos(t), 1/3*sin(t)", "compute": ["graph"]}
    jobs = _write(tmp_path / "jobs.jsonl", [*first_two, held])
    out, gate = tmp_path / "results.jsonl", tmp_path / "held-started"
    argv = [sys.executable, "-c", _HELD_BATCH, str(jobs), str(out), str(gate)]
    proc = subprocess.Popen(argv, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, cwd=Path(__file__).parent.parent)
    try:
        _wait_for(lambda: gate.exists() and out.exists()
                  and out.read_text().count("\n") >= 2, 120, "two results and the held job")
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the batch and its workers, mid-job
        proc.wait()
    written = out.read_text().splitlines()
    assert sorted(json.loads(line)["id"] for line in written) == ["first", "second"]
    summary = run_batch(jobs, out, workers=1, resume=True)
    assert summary.skipped == 2
    final = out.read_text().splitlines()
    assert [json.loads(line)["id"] for line in final] == ["first", "second", "held"]
    assert sorted(final[:2]) == sorted(written)  # the records of the killed run
    third = json.loads(final[2])
    assert third["status"] == "ok" and third["result"]["graph"]["faces"]


def test_regression_results_keep_the_mode_of_the_file(tmp_path):
    # The final rewrite in job order went through mkstemp, which made the file private.
    jobs = _write(tmp_path / "jobs.jsonl", EIGHT_JOBS[:1])
    out = tmp_path / "results.jsonl"
    out.write_text("")
    out.chmod(0o644)
    run_batch(jobs, out, workers=1, resume=True)
    assert out.stat().st_mode & 0o777 == 0o644


def test_resume_runs_again_a_job_whose_task_did_not_return(tmp_path):
    jobs = _write(tmp_path / "jobs.jsonl", EIGHT_JOBS[:1])
    out = tmp_path / "results.jsonl"
    lost = {"id": "circles", "status": "error", "result": {}, "timings": {}, "worker": None,
            "error": {"type": "KilledWorker", "exit_code": 1, "message": "..."}}
    out.write_text(json.dumps(lost) + "\n")
    summary = run_batch(jobs, out, workers=1, resume=True)
    assert summary.skipped == 0
    assert [(r["id"], r["status"]) for r in _records(out)] == [("circles", "ok")]


def test_resume_drops_a_torn_last_line(tmp_path):
    jobs = _write(tmp_path / "jobs.jsonl", EIGHT_JOBS[:1])
    out = tmp_path / "results.jsonl"
    out.write_text('{"id": "circles", "sta')  # a crash in the middle of a line
    summary = run_batch(jobs, out, workers=1, resume=True)
    assert summary.skipped == 0 and [r["id"] for r in _records(out)] == ["circles"]


def test_a_killed_worker_loses_no_job(tmp_path):
    # The job "held" waits on its first worker until the test kills that worker (the worker
    # writes its pid to a gate file, then blocks: an event, not a sleep; regression: a
    # "slow" job of a few seconds had finished on a fast machine before the test looked for
    # its worker). The job runs again, unheld, on a restarted or the other worker.
    jobs = _write(tmp_path / "jobs.jsonl", [
        {"id": "held", "a": CIRCLE, "b": "1/6*cos(t), 1/3*sin(t)", "compute": ["graph"]},
        *({"id": f"quick{k}", "a": CIRCLE, "b": f"1/{k + 2}*cos(t), 1/3*sin(t)"}
          for k in range(4)),
    ])
    out, gate = tmp_path / "results.jsonl", tmp_path / "held-by"

    def hold_the_first_run() -> None:
        """On a worker: its batch.run_job holds the job "held" if it is the first to run it."""
        import minkowski_exact.batch as batch
        real_run_job = batch.run_job

        def run_job(job):
            if job.id == "held":
                try:
                    fd = os.open(gate.with_suffix(".lock"), os.O_CREAT | os.O_EXCL)
                except FileExistsError:  # a later run: compute it
                    return real_run_job(job)
                os.close(fd)
                gate.with_suffix(".tmp").write_text(str(os.getpid()))
                gate.with_suffix(".tmp").rename(gate)  # the pid appears whole
                threading.Event().wait()  # until this worker is killed
            return real_run_job(job)

        batch.run_job = run_job

    with dask.config.set({"distributed.scheduler.allowed-failures": ALLOWED_FAILURES}):
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                               dashboard_address=None)
    with cluster, Client(cluster) as client:
        client.run(hold_the_first_run)
        result: dict = {}
        runner = threading.Thread(
            target=lambda: result.update(summary=run_batch(jobs, out, client=client)))
        runner.start()
        _wait_for(gate.exists, 120, "the held job to start")
        os.kill(int(gate.read_text()), signal.SIGKILL)
        runner.join(300)
        assert not runner.is_alive()
    records = _records(out)
    assert sorted(r["id"] for r in records) == ["held", "quick0", "quick1", "quick2", "quick3"]
    held = next(r for r in records if r["id"] == "held")
    assert held["status"] == "ok" and held["result"]["graph"]["faces"]


def test_star_cli_args_are_the_star(eight_results):
    # The star's job above is the STAR_ARGS command line of the other tests.
    jobs, _, _ = eight_results
    star = next(job for job in jobs if job.id == "star")
    assert [star.a, star.b, "--window", *star.window] == STAR_ARGS


def test_polygon_specs_in_jobs_are_the_piecewise_spelling():
    # Issue 31: polygon(...) specs are read in batch jobs as on the command line.
    square = ("t, 0; t in [0, 1] | 1, t; t in [0, 1] | 1 - t, 1; t in [0, 1] | "
              "0, 1 - t; t in [0, 1]")
    pen = "cos(t)/4, sin(t)/4"
    short, long = (run_job(Job.from_json({"id": "p", "a": a, "b": pen, "compute": ["graph"]}))
                   for a in ("polygon(0 0, 1 0, 1 1, 0 1)", square))
    assert short["status"] == long["status"] == "ok"
    assert short["result"] == long["result"]
