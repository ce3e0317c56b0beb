"""Jobs of a batch: one certified computation described by one line of JSON, and its result.

A job is ``{"id": "j1", "a": SPEC, "b": SPEC, "op": "sum", "window": null, "compute":
["points"]}``:

* ``op``: ``sum`` (A ⊕ B), ``product`` (A ⊗ B) or ``offset`` (A at ``"distance"`` d,
  instead of ``b``);
* ``compute``: any of ``points`` (what ``minkowski-exact points --json`` prints for the
  job), ``graph`` (what ``graph --json`` prints; for an offset, what ``offset --json``
  prints), ``degrees`` (the faces with their covering degrees: the ``faces`` of
  ``graph --json``) and ``region`` (the sum inside the window as GeoJSON geometry with
  its area, at ``"tol"``, default 1e-6);
* optional limits ``timeout`` (seconds, :func:`~minkowski_exact.limits.time_limit`),
  ``prec_cap``, ``max_degree``, and ``digits`` (default 12) for the enclosures;
* a missing ``id`` is a hash of the job's content.

:func:`run_job` computes one job in this process and never raises for a failure of the
job itself: the result is ``{"id", "status": "ok" | "error", "result": {...}, "error":
{"type", "exit_code", "message"}, "timings": {stage: seconds}, "worker"}``. Dask runs it
on the workers (:mod:`minkowski_exact.batch`), but nothing here needs Dask.

>>> job = Job.from_json({"a": "cos(t), sin(t)", "b": "1/2*cos(t), 1/2*sin(t)",
...                      "compute": ["points", "degrees"]})
>>> job.id == Job.from_json(job.to_json()).id, job.op
(True, 'sum')
>>> record = run_job(job)
>>> record["status"], [f["degree"] for f in record["result"]["degrees"]]
('ok', [0, 2, 0, 0])
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import os
import socket
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from .analysis import MinkowskiSumAnalysis, OffsetAnalysis, minkowski_product, minkowski_sum, offset
from .envelope import parse_window
from .errors import CurveSpecError, InputError, MinkowskiError
from .limits import time_limit
from .rationals import exact_number
from .serialize import MAX_PRINTED_DIGITS, points_document

__all__ = ["COMPUTE", "OPS", "Job", "JobError", "read_jobs", "run_job"]

OPS = ("sum", "product", "offset")
COMPUTE = ("points", "graph", "degrees", "region")
_KEYS = {"id", "a", "b", "distance", "op", "window", "compute", "tol", "timeout", "prec_cap",
         "max_degree", "digits"}


class JobError(CurveSpecError):
    """A job line that is not a valid job (exit status 2, before anything runs)."""

    hint = ('a job is one JSON object per line: {"id": "j1", "a": "cos(t), sin(t)", '
            '"b": "t, t**4", "op": "sum", "window": null, "compute": ["points"]}')


@dataclass(frozen=True)
class Job:
    """One computation of a batch (see the module docstring for the fields)."""

    id: str
    a: str
    b: str | None = None
    op: str = "sum"
    distance: str | None = None
    window: tuple[str, str, str, str] | None = None
    compute: tuple[str, ...] = ("points",)
    tol: float = 1e-6
    timeout: float | None = None
    prec_cap: int | None = None
    max_degree: int | None = None
    digits: int = 12

    @classmethod
    def from_json(cls, obj: object, where: str = "job") -> Job:
        """A validated job from a decoded JSON object (``where`` names it in errors)."""
        if not isinstance(obj, dict):
            raise JobError(f"{where}: a job is a JSON object, not {type(obj).__name__}")
        unknown = sorted(set(obj) - _KEYS)
        if unknown:
            raise JobError(f"{where}: unknown field(s) {', '.join(unknown)}")
        op = obj.get("op", "sum")
        if op not in OPS:
            raise JobError(f"{where}: op must be one of {', '.join(OPS)}, not {op!r}")
        if op != "offset" and "distance" in obj:
            raise JobError(f"{where}: 'distance' is for op 'offset' only")
        if op == "offset" and "b" in obj:
            raise JobError(f"{where}: an offset takes 'distance' instead of 'b'")
        a = _spec(obj, "a", where)
        b = _spec(obj, "b", where) if op != "offset" else None
        distance = _text(obj, "distance", where) if op == "offset" else None
        window = obj.get("window")
        if window is not None:
            if not (isinstance(window, list) and len(window) == 4
                    and all(isinstance(w, str | int | float) and not isinstance(w, bool)
                            for w in window)):
                raise JobError(f"{where}: window is null or four numbers [xmin, xmax, ymin, "
                               "ymax]")
            window = tuple(str(w) for w in window)
            try:
                parse_window(window)
            except MinkowskiError as exc:  # a number's own error (no hint) needs none here
                raise JobError(f"{where}: {exc}", hint=None if exc.hint else "") from None
        compute = obj.get("compute", ["points"])
        if (not isinstance(compute, list) or not compute
                or any(c not in COMPUTE for c in compute)):
            raise JobError(f"{where}: compute is a non-empty list of {', '.join(COMPUTE)}")
        fields: dict[str, Any] = {
            "a": a, "b": b, "op": op, "distance": distance, "window": window,
            "compute": tuple(dict.fromkeys(compute)),
            "tol": _number(obj, "tol", where, 1e-6, positive=True),
            "timeout": _number(obj, "timeout", where, None, positive=True),
            "prec_cap": _integer(obj, "prec_cap", where, 64),
            "max_degree": _integer(obj, "max_degree", where, 1),
            "digits": _integer(obj, "digits", where, 1, MAX_PRINTED_DIGITS) or 12,
        }
        job_id = obj.get("id")
        if job_id is None:
            job_id = _content_hash(fields)
        elif not isinstance(job_id, str | int) or isinstance(job_id, bool) or job_id == "":
            raise JobError(f"{where}: id must be a non-empty string")
        return cls(id=str(job_id), **fields)

    def to_json(self) -> dict[str, Any]:
        """The job as a JSON object (``Job.from_json(job.to_json()) == job``)."""
        out: dict[str, Any] = {"id": self.id, "op": self.op, "a": self.a}
        if self.op == "offset":
            out["distance"] = self.distance
        else:
            out["b"] = self.b
        out.update(window=None if self.window is None else list(self.window),
                   compute=list(self.compute), tol=self.tol, digits=self.digits)
        for name in ("timeout", "prec_cap", "max_degree"):
            if getattr(self, name) is not None:
                out[name] = getattr(self, name)
        return out

    def analysis(self) -> MinkowskiSumAnalysis:
        """The analysis of the job (nothing is computed until asked for)."""
        limits: dict[str, Any] = {name: getattr(self, name)
                                  for name in ("prec_cap", "max_degree")
                                  if getattr(self, name) is not None}
        if self.op == "offset":
            return offset(self.a, self.distance, self.window, **limits)
        build = minkowski_product if self.op == "product" else minkowski_sum
        assert self.b is not None
        return build(self.a, self.b, self.window, **limits)


def read_jobs(lines: Sequence[str], source: str = "jobs") -> list[Job]:
    """Every job of a JSON-lines text (blank lines and ``#`` comments skipped), validated
    before anything runs; ids must be unique."""
    jobs: list[Job] = []
    seen: dict[str, int] = {}
    for number, line in enumerate(lines, 1):
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        where = f"{source}:{number}"
        try:
            obj = json.loads(text)
        except json.JSONDecodeError as exc:
            raise JobError(f"{where}: not JSON ({exc.msg})") from None
        except ValueError:  # json's int() of a literal past Python's digit limit
            raise JobError(f"{where}: an integer on the line has more than "
                           f"{sys.get_int_max_str_digits()} digits") from None
        except RecursionError:
            raise JobError(f"{where}: the JSON is nested too deeply") from None
        job = Job.from_json(obj, where)
        if job.id in seen:
            raise JobError(f"{where}: id {job.id!r} is used again (first on line "
                           f"{seen[job.id]})")
        seen[job.id] = number
        jobs.append(job)
    return jobs


def run_job(job: Job, clock: Callable[[], float] = time.perf_counter) -> dict[str, Any]:
    """Compute a job here; a failure of the job is recorded in the result, not raised."""
    timings: dict[str, float] = {}
    result: dict[str, Any] = {}
    record: dict[str, Any] = {"id": job.id, "status": "ok", "result": result,
                              "timings": timings, "worker": _worker_name()}
    start = clock()
    try:
        with time_limit(job.timeout):
            analysis = _timed(timings, "setup", clock, job.analysis)
            for stage in job.compute:
                result[stage] = _timed(timings, stage, clock,
                                       functools.partial(_compute, job, analysis, stage))
    except MinkowskiError as exc:
        record.update(status="error", error={"type": type(exc).__name__,
                                             "exit_code": exc.exit_code, "message": str(exc)})
    except Exception as exc:  # a bug, not the job's fault: the batch goes on, exit 1
        record.update(status="error", error={"type": type(exc).__name__, "exit_code": 1,
                                             "message": f"internal error: {exc}"})
    timings["total"] = clock() - start
    return record


def _compute(job: Job, analysis: MinkowskiSumAnalysis, stage: str) -> Any:
    """The JSON of one stage: the command line's documents where there is one."""
    if stage == "points":
        return points_document(analysis.window, analysis.characteristic_points(), job.digits)
    if stage == "graph":
        if isinstance(analysis, OffsetAnalysis):
            return analysis.offset_json(job.digits)  # what `offset --json` prints
        return analysis.graph_json(job.digits)
    if stage == "degrees":
        return analysis.faces_json()
    return _region_json(analysis, job.tol)


def _region_json(analysis: MinkowskiSumAnalysis, tol: float) -> dict[str, Any]:
    """The region as GeoJSON geometry, with its area and the certified Hausdorff bound."""
    import shapely.geometry

    region = analysis.region(tol)
    bound = max((p.bound for p in analysis.boundary_polylines(tol)), default=0.0)
    geometry = json.loads(json.dumps(shapely.geometry.mapping(region)))  # tuples -> lists
    return {"tol": tol, "bound": bound, "area": region.area, "geometry": geometry}


def _timed(timings: dict[str, float], name: str, clock: Callable[[], float],
           work: Callable[[], Any]) -> Any:
    start = clock()
    try:
        return work()
    finally:
        timings[name] = clock() - start


def _worker_name() -> str:
    """Where the job ran: the Dask worker's address, else host and process id."""
    try:
        from distributed import get_worker

        return str(get_worker().address)
    except (ImportError, ValueError):
        return f"{socket.gethostname()}:{os.getpid()}"


def _content_hash(fields: dict[str, Any]) -> str:
    text = json.dumps(fields, sort_keys=True, default=str)
    return "job-" + hashlib.sha256(text.encode()).hexdigest()[:12]


def _spec(obj: dict, name: str, where: str) -> str:
    value = obj.get(name)
    if not isinstance(value, str) or not value.strip():
        raise JobError(f"{where}: '{name}' must be a curve spec string")
    return value


def _text(obj: dict, name: str, where: str) -> str:
    """An exact number's text, read once here so that a bad one stops the batch before
    anything runs."""
    value = obj.get(name)
    if isinstance(value, bool) or not isinstance(value, str | int | float):
        raise JobError(f"{where}: '{name}' must be an exact number (a string like \"1/4\")")
    try:
        exact_number(value)
    except InputError as exc:
        raise JobError(f"{where}: '{name}': {exc}", hint="") from None
    return str(value)


def _number(obj: dict, name: str, where: str, default: float | None, *,
            positive: bool) -> float | None:
    value = obj.get(name, default)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float) \
            or not math.isfinite(value) or (positive and value <= 0):
        raise JobError(f"{where}: '{name}' must be a positive number")
    return float(value)


def _integer(obj: dict, name: str, where: str, minimum: int,
             maximum: int | None = None) -> int | None:
    value = obj.get(name)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise JobError(f"{where}: '{name}' must be an integer >= {minimum}")
    if maximum is not None and value > maximum:
        raise JobError(f"{where}: '{name}' must be an integer <= {maximum}")
    return value
