"""``python -m benchmarks.fingerprint OUT_DIR [--case NAME ...] [--timeout S]``.

The certified results of every benchmark case, written so that two versions of the code can
be compared byte for byte: one JSON file per case in ``OUT_DIR`` with the characteristic
points (``points --json`` records at 20 digits), the planar graph with its faces and
degrees (``graph --json`` at 20 digits) and the boundary arcs. A refactoring or a
hot-path change must leave every file identical::

    python -m benchmarks.fingerprint /tmp/before     # on the old code
    python -m benchmarks.fingerprint /tmp/after      # on the new code
    diff -r /tmp/before /tmp/after

A change of how numbers are refined (not of what is computed) moves the last digits of
the balls' enclosures, and the order of points with one x; ``--compare /tmp/before``
then says, case by case, whether the files are identical, equal once every decimal is
rounded to ``--digits`` (12) places and lists are taken as multisets, or different::

    python -m benchmarks.fingerprint /tmp/after --compare /tmp/before

Each case runs in its own subprocess with a time limit; a case that fails records its
error type and message (the same failure before and after is also identical).
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import time
from pathlib import Path

from benchmarks.cases import get_cases

DIGITS = 20


def fingerprint(name: str) -> dict:
    """The certified results of one case as a JSON-ready document."""
    from minkowski_exact import minkowski_sum
    from minkowski_exact.errors import MinkowskiError
    from minkowski_exact.serialize import graph_document, point_json

    case = get_cases([name])[0]
    try:
        s = minkowski_sum(case.a, case.b, case.window)
        points = [point_json(p, DIGITS) for p in s.characteristic_points()]
        graph = graph_document(s.degrees, DIGITS)
        boundary = sorted(arc.id for arc in s.boundary())
    except MinkowskiError as exc:
        return {"case": name, "error": type(exc).__name__, "message": str(exc)}
    return {"case": name, "points": points, "graph": graph, "boundary": boundary}


def _rounded(doc: object, digits: int) -> object:
    """``doc`` with every decimal string rounded to ``digits`` places and every list
    sorted (as JSON texts): what a change of refinement alone leaves unchanged."""
    if isinstance(doc, dict):
        return {k: _rounded(v, digits) for k, v in doc.items()}
    if isinstance(doc, list):
        return sorted((_rounded(v, digits) for v in doc), key=lambda v: json.dumps(v))
    if isinstance(doc, str) and re.fullmatch(r"-?\d+\.\d+", doc):
        return f"{float(doc):.{digits}f}"
    return doc


def compare(before: Path, after: Path, digits: int = 12) -> dict[str, str]:
    """Per case file of ``before``: "identical", "equal at N digits" (:func:`_rounded`),
    "missing" (not in ``after``) or "different"."""
    out = {}
    for path in sorted(before.glob("*.json")):
        other = after / path.name
        if not other.exists():
            out[path.stem] = "missing"
        elif other.read_text() == path.read_text():
            out[path.stem] = "identical"
        else:
            old, new = (_rounded(json.loads(p.read_text()), digits) for p in (path, other))
            out[path.stem] = f"equal at {digits} digits" if old == new else "different"
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.fingerprint",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("out", type=Path, help="directory for one NAME.json per case")
    ap.add_argument("--case", nargs="+", action="extend", help="case names (default: all)")
    ap.add_argument("--timeout", type=float, default=600, help="seconds per case")
    ap.add_argument("--compare", type=Path, metavar="BEFORE",
                    help="compare OUT with the fingerprints in BEFORE instead of running")
    ap.add_argument("--digits", type=int, default=12, help="places kept by --compare")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args(sys.argv[1:] if argv is None else argv)
    if args.compare:
        verdicts = compare(args.compare, args.out, args.digits)
        for name, verdict in verdicts.items():
            print(f"{name:16} {verdict}")
        return 1 if any(v in ("different", "missing") for v in verdicts.values()) else 0
    if args.worker:
        print(json.dumps(fingerprint(args.worker), indent=1, sort_keys=True))
        return 0
    args.out.mkdir(parents=True, exist_ok=True)
    root = Path(__file__).resolve().parent.parent
    for case in get_cases(args.case):
        start = time.perf_counter()
        cmd = [sys.executable, "-m", "benchmarks.fingerprint", str(args.out),
               "--worker", case.name]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout,
                                  cwd=root)
            text = proc.stdout if proc.returncode == 0 else json.dumps(
                {"case": case.name, "crash": proc.stderr.strip().splitlines()[-1:]})
        except subprocess.TimeoutExpired:
            text = json.dumps({"case": case.name, "timeout_s": args.timeout})
        (args.out / f"{case.name}.json").write_text(text)
        print(f"{case.name:16} {time.perf_counter() - start:7.1f} s", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
