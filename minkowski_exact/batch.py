"""Batches of jobs on a Dask cluster: a laptop's cores or a cluster's machines.

``minkowski-exact batch JOBS.jsonl --out RESULTS.jsonl`` (or :func:`run_batch`) reads the
jobs (:mod:`minkowski_exact.jobs`), validates all of them, and runs each as one Dask task
(:func:`minkowski_exact.jobs.run_job` on a worker):

* without a scheduler address, on an embedded ``distributed.LocalCluster`` of ``workers``
  processes (default: the number of cores), one thread each, with a memory limit per
  worker; with ``scheduler="tcp://HOST:PORT"``, on an existing cluster (started with
  ``dask scheduler`` and ``dask worker tcp://HOST:PORT`` on each machine; every worker
  needs ``minkowski_exact`` installed). Jobs travel as JSON-ready dicts and results come
  back the same way: nothing depends on one machine's paths or state;
* a worker that dies during a job (memory, a crash in a native library) is restarted by
  its nanny and the job is retried once on another worker (the scheduler's
  ``allowed-failures`` is set to 1 on the embedded cluster; set
  ``distributed.scheduler.allowed-failures: 1`` on your own scheduler); a second death
  records the job as failed (``KilledWorker``), and the batch goes on;
* each result is appended to RESULTS.jsonl as it arrives, as one line written at once and
  flushed, so an interrupted batch leaves only whole lines (a torn last line is dropped on
  resume); with ``resume=True`` the jobs already there are skipped. At the end the file
  is rewritten (atomically) in job order.

Dask is the optional extra ``batch``: ``pip install 'minkowski_exact[batch]'``.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import time
import uuid
from collections import Counter
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from .errors import MinkowskiError
from .jobs import Job, read_jobs, run_job

__all__ = ["BatchSummary", "DaskClient", "MissingBatchExtraError", "Progress", "read_jobs_file",
           "run_batch", "run_job_json"]

#: Called after each result: (record or None before the first, done, total, running).
Progress = Callable[[dict[str, Any] | None, int, int, int], None]

#: How many times the scheduler lets a task be on a worker that dies before it gives up.
ALLOWED_FAILURES = 1


class MissingBatchExtraError(MinkowskiError):
    """Dask (the ``batch`` extra) is not installed."""

    hint = "pip install 'minkowski_exact[batch]'"


class BatchSummary:
    """What a batch did: the result records in job order, and the counts."""

    def __init__(self, records: list[dict[str, Any]], skipped: int, seconds: float) -> None:
        self.records = records
        self.skipped = skipped
        self.seconds = seconds

    @property
    def by_status(self) -> Counter[str]:
        """Jobs by status (``ok``/``error``)."""
        return Counter(r["status"] for r in self.records)

    @property
    def by_error(self) -> Counter[str]:
        """Failed jobs by error type."""
        return Counter(r["error"]["type"] for r in self.records if r["status"] == "error")

    def slowest(self, count: int = 5) -> list[dict[str, Any]]:
        """The records of the slowest jobs (by their total time on the worker)."""
        return sorted(self.records, key=lambda r: -r["timings"].get("total", 0.0))[:count]


def run_job_json(job: dict[str, Any]) -> dict[str, Any]:
    """The Dask task: a job as a JSON object in, its result record out."""
    return run_job(Job.from_json(job))


def read_jobs_file(jobs_path: str | Path) -> list[Job]:
    """Every job of a JSON-lines file, validated (:func:`~minkowski_exact.jobs.read_jobs`;
    a bad line raises ``JobError`` naming ``file:line``) before anything runs.

    >>> read_jobs_file("/nonexistent.jsonl")
    Traceback (most recent call last):
    ...
    minkowski_exact.errors.MinkowskiError: cannot read the jobs file: ...
    """
    jobs_path = Path(jobs_path)
    try:
        lines = jobs_path.read_text().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise MinkowskiError(f"cannot read the jobs file: {exc}") from None
    return read_jobs(lines, jobs_path.name)


def run_batch(jobs_path: str | Path, out_path: str | Path, *, workers: int | None = None,
              scheduler: str | None = None, memory_limit: str = "auto",
              resume: bool = False, client: Any = None,
              progress: Progress | None = None) -> BatchSummary:
    """Run every job of ``jobs_path`` and write the results to ``out_path`` (see the module
    docstring). ``client`` is an existing ``distributed.Client`` to use instead of a new
    cluster (the caller then owns it); ``progress(record, done, total, running)`` is called
    after each result (``record`` None once before the first)."""
    jobs_path, out_path = Path(jobs_path), Path(out_path)
    jobs = read_jobs_file(jobs_path)
    done = _results_so_far(out_path) if resume else {}
    todo = [job for job in jobs if job.id not in done]
    start = time.perf_counter()
    if todo:
        # The cluster first: a missing Dask or an unreachable scheduler leaves an earlier
        # results file as it was.
        with DaskClient(client, scheduler, workers, memory_limit) as dask_client:
            if not resume:
                out_path.write_text("")
            _run(dask_client, todo, out_path, done, len(jobs), progress)
    elif not resume:
        out_path.write_text("")
    records = [done[job.id] for job in jobs if job.id in done]
    _rewrite(out_path, records)
    return BatchSummary(records, len(jobs) - len(todo), time.perf_counter() - start)


def _run(client: Any, todo: list[Job], out_path: Path, done: dict[str, dict[str, Any]],
         total: int, progress: Progress | None) -> None:
    """Submit the jobs and append each result as it arrives."""
    from distributed import as_completed

    # Keys name the job and this run: two batches on one scheduler with the same job ids
    # must not share tasks.
    run = uuid.uuid4().hex[:12]
    futures = {client.submit(run_job_json, job.to_json(), key=f"minkowski-{job.id}-{run}",
                             pure=False): job for job in todo}
    if progress is not None:
        progress(None, len(done), total, 0)
    with out_path.open("a", encoding="utf-8") as out:
        for future in as_completed(futures):
            job = futures[future]
            try:
                record = future.result()
            except Exception as exc:  # the task itself failed: KilledWorker, lost data...
                record = _failed(job, exc)
            out.write(json.dumps(record) + "\n")  # one write per line, then flushed
            out.flush()
            os.fsync(out.fileno())
            done[job.id] = record
            if progress is not None:
                running = sum(len(keys) for keys in client.processing().values())
                progress(record, len(done), total, running)


def _failed(job: Job, exc: BaseException) -> dict[str, Any]:
    """The record of a job whose task did not return (its worker died twice, ...): no
    ``worker``, so that a resumed batch runs the job again."""
    return {"id": job.id, "status": "error", "result": {},
            "error": {"type": type(exc).__name__, "exit_code": 1,
                      "message": f"the job's task failed: {exc}"},
            "timings": {}, "worker": None}


class DaskClient:
    """A context manager for the Dask client: the caller's, or an embedded cluster's."""

    def __init__(self, client: Any, scheduler: str | None, workers: int | None,
                 memory_limit: str) -> None:
        self.given, self.scheduler = client, scheduler
        self.workers, self.memory_limit = workers, memory_limit
        self.owned: list[Any] = []

    def __enter__(self) -> Any:
        if self.given is not None:
            return self.given
        try:
            import dask
            from distributed import Client, LocalCluster
        except ImportError as exc:
            raise MissingBatchExtraError(
                "batches need Dask (the 'batch' extra)") from exc
        if self.scheduler is not None:
            client = Client(self.scheduler)
            self.owned = [client]
            return client
        with dask.config.set({"distributed.scheduler.allowed-failures": ALLOWED_FAILURES}):
            cluster = LocalCluster(n_workers=self.workers or os.cpu_count() or 1,
                                   threads_per_worker=1, processes=True,
                                   memory_limit=self.memory_limit, dashboard_address=None)
        client = Client(cluster)
        self.owned = [client, cluster]
        return client

    def __exit__(self, *exc: object) -> None:
        for thing in self.owned:
            thing.close()


def _results_so_far(out_path: Path) -> dict[str, dict[str, Any]]:
    """The records already in a results file, by job id: a torn last line is dropped (the
    file truncated to its whole lines), and a job whose task did not return (no
    ``worker``: a dead worker, a lost connection) is left to run again."""
    if not out_path.exists():
        return {}
    records: dict[str, dict[str, Any]] = {}
    text = out_path.read_text(encoding="utf-8")
    whole = text if text.endswith("\n") else text[: text.rfind("\n") + 1]
    for number, line in enumerate(whole.splitlines(), 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
            if record["worker"] is not None:
                records[record["id"]] = record
        except (json.JSONDecodeError, TypeError, KeyError):
            raise MinkowskiError(f"{out_path}:{number}: not a result record of a batch; "
                                 "resume only a file this command wrote") from None
    if whole != text:
        os.truncate(out_path, len(whole.encode("utf-8")))  # no rewrite: the lines stay
    return records


def _rewrite(out_path: Path, records: Iterable[dict[str, Any]]) -> None:
    """Replace the results file by the records in job order (write, then rename)."""
    fd, tmp = tempfile.mkstemp(dir=out_path.parent, prefix=out_path.name, suffix=".tmp")
    with os.fdopen(fd, "w", encoding="utf-8") as out:
        for record in records:
            out.write(json.dumps(record) + "\n")
        out.flush()
        os.fsync(out.fileno())  # on disk before it replaces the fsynced results
    shutil.copymode(out_path, tmp)  # mkstemp makes it private; keep the file's own mode
    os.replace(tmp, out_path)
    directory = os.open(out_path.parent, os.O_RDONLY)
    try:
        os.fsync(directory)  # the rename itself
    finally:
        os.close(directory)
