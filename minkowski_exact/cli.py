"""Command line of minkowski_exact (``minkowski-exact``).

One function per subcommand (``_cmd_<name>``), registered in :func:`build_parser`; every
handler runs inside :func:`_run`, which turns a :class:`MinkowskiError` into its exit status
and a one-line ``error: ...`` (plus ``hint: ...``) on stderr, with a traceback only under
``--debug``.

Every command that computes an analysis takes the resource limits ``--timeout SECONDS``
(:func:`~minkowski_exact.limits.time_limit` around the whole command; exit 2 with
``TimeLimitError``'s message), ``--prec-cap BITS`` (highest arb precision, at least 64;
exit 4 when a certificate needs more) and ``--max-degree N`` (largest curve degree
accepted; exit 2 above it), before or after the subcommand name.

>>> main(["curve", "t, t^2"])  # doctest: +ELLIPSIS
x(t) = t
...
0
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import time
from collections import Counter
from collections.abc import Callable, Sequence
from typing import Any

from flint import arb

from minkowski_exact import __version__
from minkowski_exact.algebra.precision import DEFAULT_PREC_CAP
from minkowski_exact.analysis import MinkowskiSumAnalysis, OffsetAnalysis, offset_circle
from minkowski_exact.convolution import MinkowskiProduct, MinkowskiSum
from minkowski_exact.curves import Curve, Operand, Shape, parse_curve, to_fmpq
from minkowski_exact.envelope import parse_window
from minkowski_exact.errors import InputError, MinkowskiError, NonGenericError, OnEnvelopeError
from minkowski_exact.examples import EXAMPLES
from minkowski_exact.filled import check_filled
from minkowski_exact.limits import time_limit
from minkowski_exact.options import MAX_CURVE_DEGREE, Options
from minkowski_exact.regions import FILL_RULES
from minkowski_exact.serialize import MAX_PRINTED_DIGITS, points_document, side_name

# SymPy (about half a second to import) and rich are imported by the commands that use
# them, so that start-up stays short: `example star` needs rich but not SymPy, `--help`
# neither.

__all__ = ["build_parser", "curve_summary", "main"]

Handler = Callable[[argparse.Namespace], int]


def curve_summary(curve: Curve) -> dict[str, Any]:
    """Everything ``curve`` reports, as JSON-ready values (exact numbers as strings).

    >>> curve_summary(Curve.circle())["point_at_infinity"]
    ['-1', '0']
    """
    import sympy

    x, y = curve.as_sympy()
    assert curve.domain is not None  # always set once a Curve is constructed
    bounds = curve.domain.bounds
    infinity = curve.point_at_infinity()
    return {
        "param": curve.param,
        "x": str(x),
        "y": str(y),
        "domain": {
            "kind": curve.domain.kind,
            "bounds": None if bounds is None else [str(b) for b in bounds],
        },
        "degree": curve.degree,
        "closed": curve.is_closed,
        "polynomial": curve.is_polynomial,
        "point_at_infinity": None if infinity is None else [str(v) for v in infinity],
        "linear_component": curve.has_linear_component(),
        "trig": curve.trig,
        "angle": str(curve.theta_offset + 2 * sympy.atan(curve.symbol)) if curve.trig else None,
    }


def _cmd_curve(args: argparse.Namespace) -> int:
    """``curve SPEC [--json]``: the exact rational form of a curve and its properties."""
    curve = Curve.parse_one(args.spec)
    assert curve.domain is not None
    info = curve_summary(curve)
    if args.json:
        print(json.dumps(info, indent=2))
        return 0
    p = info["param"]
    yes_no = {True: "yes", False: "no"}
    infinity = info["point_at_infinity"]
    lines = [
        f"x({p}) = {info['x']}",
        f"y({p}) = {info['y']}",
        f"domain: {curve.domain.describe(p)}",
        f"degree: {info['degree']}",
        f"closed: {yes_no[info['closed']]}",
        "point at infinity: "
        + (f"{p} = oo -> ({infinity[0]}, {infinity[1]})" if infinity else "none"),
        f"linear component: {yes_no[info['linear_component']]}",
    ]
    if info["trig"]:
        lines.append(f"trigonometric input: angle t = {info['angle']}")
    print("\n".join(lines))
    return 0


def _progress_printer() -> Callable[[str], None]:
    """Progress lines on stderr once a computation has run for about a second: a new
    stage is always shown, repeats of one stage at most once a second. A stage is the
    message before its colon with its numbers blanked ("points of the envelope on 12
    candidate line(s)" and "... on 7 ..." are one stage: a glyph printed a hundred)."""
    start = time.monotonic()
    last_at, last_stage = [0.0], [""]

    def report(message: str) -> None:
        now = time.monotonic()
        stage = re.sub(r"[0-9]+", "#", message.split(":")[0])
        if now - start >= 1.0 and (stage != last_stage[0] or now - last_at[0] >= 1.0):
            print(f"[{now - start:6.1f} s] {message} ...", file=sys.stderr, flush=True)
            last_at[0], last_stage[0] = now, stage

    return report


#: The smallest --prec-cap: every certified loop starts at 64 bits, so a lower cap could
#: never certify anything.
MIN_PREC_CAP = 64


def _analysis(a: Operand | str, b: Operand | str,
              window: Sequence[object] | None,
              args: argparse.Namespace, *, progress: bool = True,
              cls: type[MinkowskiSumAnalysis] = MinkowskiSumAnalysis,
              stroke: bool = False) -> MinkowskiSumAnalysis:
    """The analysis of A ⊕ B (A ⊗ B with --product; the stroke of path A with pen B
    with ``stroke``) with the limits of the command line (--prec-cap, --max-degree)."""
    ca = parse_curve(a) if isinstance(a, str) else a
    cb = parse_curve(b) if isinstance(b, str) else b
    convolution = MinkowskiProduct() if getattr(args, "product", False) else None
    # --timeout is applied by _run around the whole command, not per call.
    options = Options(prec_cap=_limit(args, "prec_cap", DEFAULT_PREC_CAP),
                      max_degree=_limit(args, "max_degree", MAX_CURVE_DEGREE),
                      progress=_progress_printer() if progress else None)
    filled = args.fill_rule if getattr(args, "filled", False) or stroke else None
    return cls(ca, cb, parse_window(window), convolution, options=options, filled=filled,
               stroke=stroke)


def _operands(args: argparse.Namespace) -> tuple[Operand, Operand]:
    """A and B of a pair command (B reflected with ``--reflect-b``)."""
    a, b = _given_operands(args)
    return a, b.reflected() if getattr(args, "reflect_b", False) else b


def _given_operands(args: argparse.Namespace) -> tuple[Operand, Operand]:
    """A and B as given: two specs, or a file's shape (``--glyph FONT:CHAR`` or
    ``--svg FILE[#ID]``) as A and one spec."""
    if args.glyph is None and args.svg is None:
        if args.b is None:
            raise InputError("give two curves A and B (or --glyph/--svg and B)")
        return parse_curve(args.a), parse_curve(args.b)
    if args.b is not None:
        raise InputError("with --glyph or --svg (the first operand) give only the curve B")
    return _file_operand(args), parse_curve(args.a)


def _file_operand(args: argparse.Namespace) -> Shape:
    """The shape of ``--glyph FONT:CHAR`` or ``--svg FILE[#ID]`` (one of them is given)."""
    if args.glyph is not None and args.svg is not None:
        raise InputError("give one of --glyph and --svg (the first operand)")
    if args.svg is not None:
        path, _, element = args.svg.partition("#")
        return Shape.from_svg(path, element or None)
    font, sep, char = args.glyph.rpartition(":")
    if args.glyph.endswith("::"):  # the colon's own glyph
        font, sep, char = args.glyph[:-2], ":", ":"
    if not sep or not font:
        raise InputError(f"--glyph is FONT:CHAR, e.g. DejaVuSans.ttf:o, got {args.glyph!r}")
    return Shape.from_glyph(font, char)


def _limit(args: argparse.Namespace, name: str, default: int) -> int:
    value = getattr(args, name, None)
    return default if value is None else value


def _print_points(analysis: MinkowskiSumAnalysis, args: argparse.Namespace,
                  title: str | None = None) -> int:
    """Shared output of ``points`` and ``example``: a rich table or the JSON contract."""
    points = analysis.characteristic_points()
    if args.json:
        print(json.dumps(points_document(analysis.window, points, args.digits), indent=2))
        return 0
    from rich.console import Console
    from rich.table import Table

    window = ", ".join(str(w) for w in analysis.window)
    table = Table(title=title or f"characteristic points in [{window}]")
    for column in ("#", "kind", "x", "y", "u", "v"):
        table.add_column(column, justify="right" if column == "#" else "left")
    digits = min(args.digits, 6)  # the table is for reading; --json has the enclosures
    for i, p in enumerate(points, 1):
        kind = p.kind + (f" (+{', '.join(p.also)})" if p.also else "")
        params = [pre.parameter_text(digits) for pre in p.pairs]
        table.add_row(
            str(i),
            kind,
            _mid_text(p.x, digits),
            _mid_text(p.y, digits),
            "\n".join(u for u, _ in params),
            "\n".join(v for _, v in params),
        )
    Console().print(table)
    counts = Counter(p.kind for p in points)
    print(f"{len(points)} points: " + ", ".join(f"{n} {k}" for k, n in sorted(counts.items())))
    return 0


def _mid_text(ball: arb, digits: int) -> str:
    """A ball's midpoint for display; the certified enclosure is in --json."""
    return f"{float(ball.mid()):.{digits}f}"


def _cmd_points(args: argparse.Namespace) -> int:
    """``points A B [--window ...] [--json] [--digits N]``: certified characteristic points."""
    return _print_points(_analysis(*_operands(args), args.window, args), args)


def _cmd_graph(args: argparse.Namespace) -> int:
    """``graph A B [--window ...] [--json]``: the planar graph, its faces and degrees."""
    analysis = _analysis(*_operands(args), args.window, args)
    doc = analysis.graph_json(args.digits)
    if args.json:
        print(json.dumps(doc, indent=2))
        return 0
    from rich.console import Console
    from rich.table import Table

    boundary = sum(1 for e in doc["edges"] if e["boundary"])
    print(f"window [{', '.join(doc['window'])}]: {len(doc['vertices'])} vertices on "
          f"{len(analysis.sweep.lines)} critical lines, {len(doc['edges'])} monotone arcs "
          f"({boundary} on the boundary), {len(doc['faces'])} faces")
    table = Table(title="faces (degree = covering degree; certified twice)")
    filled = analysis.filled is not None
    for column in ("face", "degree", "sample point", "arcs", *(["in region"] * filled)):
        table.add_column(column)
    for f in doc["faces"]:
        arcs = sum(1 for e in doc["edges"] if f["id"] in (e["face_below"], e["face_above"]))
        label = "outside the window" if f["unbounded"] else ", ".join(f["sample"])
        degree = "-" if f["degree"] is None else str(f["degree"])
        inside = ["yes" if f["in_region"] else "no"] if filled else []
        table.add_row(str(f["id"]), degree, label, str(arcs), *inside)
    Console().print(table)
    return 0


def _cmd_plot(args: argparse.Namespace) -> int:
    """``plot A B --out FILE.(png|svg) [--window ...] [--internal] [--tol T]
    [--points | --no-points]``."""
    _check_output(args.out, (".png", ".svg"))
    analysis = _analysis(*_operands(args), args.window, args)
    # the file's name, not its directories: the title stays one short line
    source = (f"glyph {os.path.basename(args.glyph)}" if args.glyph
              else f"svg {os.path.basename(args.svg)}" if args.svg else None)
    first = source or f"({args.a})"
    second = args.a if source else args.b
    _write_plot(analysis, args, f"{first} {analysis.convolution.symbol} ({second})")
    return 0


def _write_plot(analysis: MinkowskiSumAnalysis, args: argparse.Namespace, title: str) -> None:
    """The picture of ``--out`` (``plot``, ``offset --out X.png``)."""
    path = analysis.plot(args.out, tol=args.tol, internal=args.internal,
                         mark_points=getattr(args, "points", None), title=title)
    print(f"wrote {path}")


def _cmd_region(args: argparse.Namespace) -> int:
    """``region A B --out FILE.(svg|dxf|geojson) [--tol T] [--internal] [--filled]``."""
    _check_region_output(args, (".svg", ".dxf", ".geojson"))
    analysis = _analysis(*_operands(args), args.window, args)
    _write_region(analysis, args)
    return 0


def _check_region_output(args: argparse.Namespace, suffixes: tuple[str, ...]) -> None:
    """:func:`_check_output` of ``--out``, and ``--units`` only for a DXF file."""
    from minkowski_exact.export import DXF_UNITS  # (not at start-up: a few ms)

    _check_output(args.out, suffixes)
    if args.units not in DXF_UNITS:
        raise InputError(f"--units is one of {', '.join(DXF_UNITS)}, not {args.units!r}")
    if args.units != "unitless" and not args.out.lower().endswith(".dxf"):
        raise InputError("--units is for a .dxf file (SVG and GeoJSON have no drawing units)")


def _write_region(analysis: MinkowskiSumAnalysis, args: argparse.Namespace) -> None:
    """The region file of ``--out`` (``region``, ``offset --out``)."""
    tol = 1e-6 if args.tol is None else args.tol
    path = analysis.write_region(args.out, tol, internal=args.internal, units=args.units,
                                 boundary=args.boundary)
    print(f"wrote {path}")


def _cmd_stroke(args: argparse.Namespace) -> int:
    """``stroke PATH PEN --out FILE [--tol T] [--units U] [--boundary B]``: the stroke
    of a path (open or closed; or --glyph/--svg) with a filled pen, written as a region
    file (or a picture, ``.png``)."""
    _check_region_output(args, (".svg", ".dxf", ".geojson", ".png"))
    if args.filled:
        raise InputError("a stroke fills the pen and not the path: leave out --filled")
    path, pen = _operands(args)
    analysis = _analysis(path, pen, args.window, args, stroke=True)
    if args.out.lower().endswith(".png"):
        _write_plot(analysis, args, "stroke")
    else:
        _write_region(analysis, args)
    return 0


def _cmd_font(args: argparse.Namespace) -> int:
    """``font FONT.ttf --pen SPEC (--filled | --stroke) [--chars ...] --out OUT.(ttf|otf)``:
    the glyphs offset or stroked by the pen, written as a new font; a glyph that fails is
    listed (exit 0 when the font was written)."""
    from minkowski_exact.fonts import offset_font

    _check_output(args.out, (".ttf", ".otf"))
    if not os.path.isfile(args.font):
        raise InputError(f"cannot read the font {args.font}: no such file")
    report = offset_font(args.font, args.pen, args.out, list(args.chars),
                         filled=not args.stroke, tol=args.tol, progress=_progress_printer(),
                         workers=args.workers, scheduler=args.scheduler)
    for char, bound in report.bounds.items():
        print(f"{char!r}: within {bound:.3g} em")
    for char, why in report.failed.items():
        print(f"{char!r}: not written ({why})")
    print(f"wrote {report.path}: {len(report.bounds)} glyphs, {len(report.failed)} failed, "
          f"within {report.bound:.3g} em")
    return 0


def _check_output(path: str, suffixes: tuple[str, ...] = ()) -> None:
    """Refuse, before any computation, an output file that cannot be written: a wrong
    extension (one of ``suffixes``), a missing or unwritable folder, a folder's name.

    >>> _check_output("x.txt", (".svg",))
    Traceback (most recent call last):
    ...
    minkowski_exact.errors.InputError: --out must name a .svg file, not 'x.txt'
    """
    if suffixes and not path.lower().endswith(suffixes):
        names = ", ".join(suffixes[:-1]) + (" or " if len(suffixes) > 1 else "") + suffixes[-1]
        raise InputError(f"--out must name a {names} file, not {path!r}")
    folder = os.path.dirname(path) or "."
    if not os.path.isdir(folder):
        raise InputError(f"cannot write {path}: the folder {folder} does not exist")
    if os.path.isdir(path):
        raise InputError(f"cannot write {path}: it is a folder")
    if not os.access(folder, os.W_OK) or (os.path.exists(path) and not os.access(path, os.W_OK)):
        raise InputError(f"cannot write {path}: permission denied")


def _cmd_offset(args: argparse.Namespace) -> int:
    """``offset CURVE D [--window ...] [--json] [--out FILE]``: the offsets at distance D
    (curve ⊕ circle); the curve may be ``--glyph``/``--svg`` (then D alone), ``--out``
    writes the trimmed offset's region (or its picture, ``.png``)."""
    if (args.glyph is None and args.svg is None) == (args.curve is None):
        raise InputError("give the curve and D, or --glyph/--svg and D")
    if args.out is not None:
        _check_region_output(args, (".svg", ".dxf", ".geojson", ".png"))
    elif args.units != "unitless" or args.boundary or args.internal or args.tol:
        raise InputError("--tol, --units, --boundary and --internal are for the file of --out")
    curve = parse_curve(args.curve) if args.curve is not None else _file_operand(args)
    analysis, not_given = _offset_analysis(curve, args)
    if args.json:
        document = analysis.offset_json(args.digits)
        print(json.dumps(document if not_given is None else {**document, "not_given": not_given},
                         indent=2))
    else:
        _print_offset(analysis, args)
    if args.out is not None and args.out.lower().endswith(".png"):
        _write_plot(analysis, args, f"offset at distance {args.d}")
    elif args.out is not None:
        _write_region(analysis, args)
    return 0


def _offset_analysis(curve: Operand, args: argparse.Namespace
                     ) -> tuple[OffsetAnalysis, str | None]:
    """The offsets of ``offset``, computed. When the untrimmed offsets of closed contours
    are degenerate (the inner offsets of a slot as wide as 2D touch, say) but the filled
    shape grown by D is not (its sweep keeps only the pairs that can bound it), that
    one's outer offset, with what could not be given (also on stderr)."""
    def computed(filled: bool) -> OffsetAnalysis:
        options = argparse.Namespace(**{**vars(args), "filled": filled})
        analysis = _analysis(curve, offset_circle(args.d), args.window, options,
                             cls=OffsetAnalysis)
        assert isinstance(analysis, OffsetAnalysis)
        analysis.characteristic_points()
        analysis.faces()
        return analysis

    if args.filled:
        return computed(True), None
    try:
        return computed(False), None
    except NonGenericError as exc:
        try:
            check_filled(curve, Curve.circle(), MinkowskiSum(), args.fill_rule)
        except InputError:
            raise exc from None  # an open curve has no filled shape to grow
        analysis = computed(True)
        why = (f"the untrimmed offsets cannot be given ({exc}); below is the outer offset, "
               "the boundary of the filled shape grown by D (--filled)")
        print(f"note: {why}", file=sys.stderr)
        return analysis, why


def _print_offset(analysis: OffsetAnalysis, args: argparse.Namespace) -> None:
    """The points table and the arcs per side of ``offset``."""
    arcs = [{"id": a.id, "side": side_name(analysis.side(a)),
             "trimmed": analysis.degrees.is_boundary(a)} for a in analysis.edges()]
    _print_points(analysis, args, title=f"offset at distance {args.d}: characteristic points")
    for side, label in (("left", "left offset"), ("right", "right offset"),
                        ("neither", "end caps and corner copies")):
        kept = sum(1 for a in arcs if a["side"] == side and a["trimmed"])
        total = sum(1 for a in arcs if a["side"] == side)
        if total or side != "neither":
            print(f"{label}: {total} monotone arcs untrimmed, {kept} kept by the trimming")


def _cmd_degree(args: argparse.Namespace) -> int:
    """``degree A B X Y [--json]``: the covering degree at a rational point (exit 3 on Γ)."""
    curves = 1 if args.glyph or args.svg else 2
    if len(args.operands) != curves + 2:
        raise InputError(f"degree takes {'B' if curves == 1 else 'A B'} X Y, got "
                         f"{len(args.operands)} values")
    *specs, args.x, args.y = args.operands
    args.a, args.b = (*specs, None) if curves == 1 else specs
    a, b = _operands(args)
    x, y = (to_fmpq(v) for v in (args.x, args.y))
    # The count needs no window; one around the point keeps unbounded envelopes legal. A
    # filled sum (bounded: closed contours) takes its whole one: a point on Γ is placed by
    # the sweep, which must see the faces on both sides.
    window = args.window or (None if args.filled else (x - 1, x + 1, y - 1, y + 1))
    analysis = _analysis(a, b, window, args, progress=False)
    if not args.filled:
        count = analysis.degree_at((x, y))
        print(json.dumps({"degree": count}) if args.json else f"degree at ({x}, {y}): {count}")
        return 0
    # The filled sum: in or out is the answer (a face of degree 0 may be inside it); a
    # point of Γ off the region's boundary has an answer but no degree. A point with a
    # preimage is in the sum: only degree 0 or Γ asks the filled test.
    try:
        degree: int | None = analysis.degree_at((x, y))
    except OnEnvelopeError:
        degree = None
    inside = True if degree else analysis.in_region((x, y))
    if args.json:
        print(json.dumps({"degree": degree, "in_region": inside}))
    else:
        print(f"({x}, {y}) is {'inside' if inside else 'outside'} the filled sum (degree "
              f"{'undefined: on the envelope' if degree is None else degree})")
    return 0


def _cmd_batch(args: argparse.Namespace) -> int:
    """``batch JOBS.jsonl --out RESULTS.jsonl [--workers N | --scheduler ADDR] [--resume]``:
    every job on a Dask cluster (:mod:`minkowski_exact.batch`), with a progress bar and a
    summary table; exit 0 when the batch ran, whatever its jobs did."""
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn
    from rich.table import Table

    from minkowski_exact.batch import read_jobs_file, run_batch

    read_jobs_file(args.jobs)  # a bad line: its one-line error, before any progress bar
    _check_output(args.out)
    failed = [0]
    with Progress(TextColumn("{task.description}"), BarColumn(),
                  TextColumn("{task.completed}/{task.total}"), TimeRemainingColumn(),
                  console=Console(stderr=True)) as bar:
        task = bar.add_task("starting the cluster", total=None)

        def report(record: dict | None, done: int, total: int, running: int) -> None:
            if record is not None and record["status"] != "ok":
                failed[0] += 1
            bar.update(task, completed=done, total=total, description=(
                f"done {done - failed[0]}  failed {failed[0]}  running {running}"))

        summary = run_batch(args.jobs, args.out, workers=args.workers,
                            scheduler=args.scheduler, memory_limit=args.memory_limit,
                            resume=args.resume, progress=report)
    table = Table(title=f"{len(summary.records)} jobs in {summary.seconds:.1f} s "
                        f"({summary.skipped} already in {args.out})")
    for column in ("status", "error type", "jobs"):
        table.add_column(column)
    for status, count in sorted(summary.by_status.items()):
        table.add_row(status, "", str(count))
    for kind, count in sorted(summary.by_error.items()):
        table.add_row("error", kind, str(count))
    console = Console()
    console.print(table)
    slow = Table(title="slowest jobs")
    for column in ("id", "status", "seconds", "worker"):
        slow.add_column(column)
    for record in summary.slowest():
        slow.add_row(record["id"], record["status"],
                     f"{record['timings'].get('total', 0.0):.2f}", str(record["worker"]))
    console.print(slow)
    return 0


def _cmd_example(args: argparse.Namespace) -> int:
    """``example NAME``: run one of the paper's examples and print its table."""
    ex = EXAMPLES.get(args.name)
    if ex is None:
        raise InputError(f"unknown example {args.name!r}; known: {', '.join(EXAMPLES)}")
    analysis = _analysis(*ex.curves(), ex.window, args)  # ex.a, ex.b without parsing
    if not args.json:
        print(f"{ex.title}\n  A = {ex.a}\n  B = {ex.b}")
    return _print_points(analysis, args)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with all subcommands.

    >>> build_parser().parse_args(["curve", "t, t^2"]).spec
    't, t^2'
    """
    parser = argparse.ArgumentParser(
        prog="minkowski-exact",
        description="Exact, certified Minkowski sums of planar parametric curves.",
    )
    parser.add_argument("--version", action="version", version=f"minkowski-exact {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks of errors")
    _add_limit_options(parser, default=None)
    # Subcommands accept --debug (and the limits) too; SUPPRESS keeps them from resetting
    # the global values.
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument(
        "--debug", action="store_true", default=argparse.SUPPRESS, help="show tracebacks of errors"
    )
    limits = argparse.ArgumentParser(add_help=False)
    _add_limit_options(limits, default=argparse.SUPPRESS)
    computing = [common, limits]
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    curve = sub.add_parser(
        "curve",
        parents=[common],
        help="show the exact rational form of a curve",
        description='Parse a curve spec "X(t), Y(t)" or "X(t), Y(t); t in [a, b]" and show '
        "its exact rational form, domain, degree and properties.",
    )
    curve.add_argument("spec", help='curve, e.g. "cos(t), sin(t)" or "t, t^4; t in [-1, 1]"')
    curve.add_argument("--json", action="store_true", help="print one JSON object")
    curve.set_defaults(handler=_cmd_curve)

    points = _add_pair_command(
        sub, computing, "points", _cmd_points,
        help="certified characteristic points of the envelope of A ⊕ B (or A ⊗ B)",
        description="Turning points, cusps, inflections, self-intersections and border "
        "points of the Minkowski sum envelope, each certified (paper §5).",
    )
    _add_output_options(points, window=True)

    graph = _add_pair_command(
        sub, computing, "graph", _cmd_graph,
        help="planar graph isotopic to the envelope, face degrees and boundary",
        description="The curve description graph of the envelope in the window (paper §6), "
        "every face's covering degree (crossing rule and exact count) and the boundary "
        "arcs (paper §7).",
    )
    _add_output_options(graph, window=True)

    plot = _add_pair_command(
        sub, computing, "plot", _cmd_plot,
        help="picture of the faces (by degree), boundary, internal arcs and points",
        description="Draw the Minkowski sum in the window: faces filled by covering degree, "
        "the boundary solid, internal envelope arcs dashed (with --internal), and the "
        "characteristic points marked as in the paper's Fig. 7 (--points; by default only "
        "when they are few). The view frames what is drawn, not the window.",
    )
    plot.add_argument("--out", required=True, help="output file, .png or .svg")
    plot.add_argument("--window", nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                      help="rectangle with rational corners")
    plot.add_argument("--internal", action="store_true", help="draw the internal arcs too")
    plot.add_argument("--tol", type=_positive_number("the tolerance"), default=None,
                      help="approximation tolerance (default: a quarter of a pixel of the "
                      "picture, which frames the shape drawn)")
    plot.add_argument("--points", action=argparse.BooleanOptionalAction, default=None,
                      help="mark the characteristic points (default: only when they are "
                      "few; export.MAX_MARKED_POINTS)")

    region = _add_pair_command(
        sub, computing, "region", _cmd_region,
        help="the Minkowski sum as a region file: SVG or DXF curves, or GeoJSON",
        description="The region (the sum of the curves, or of the filled shapes with "
        "--filled) inside the window, its boundary approximated within --tol with a "
        "certified Hausdorff bound, which the file's metadata records; SVG (one path, "
        "even-odd fill), DXF (layers REGION and INTERNAL, for CAD) or GeoJSON.",
    )
    _add_region_file_options(region, required=True, suffixes=".svg, .dxf or .geojson")
    region.add_argument("--window", nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                        help="rectangle with rational corners")

    stroke = _add_pair_command(
        sub, computing, "stroke", _cmd_stroke,
        help="the stroke of a path with a filled pen, as a region file",
        description="The stroke of PATH (open or closed: pieces joined by '|', an SVG path "
        "without Z, a glyph) with the filled PEN (a disk gives round joins and caps, an "
        "ellipse or polygon a calligraphic nib): PATH ⊕ PEN, exactly, its boundary "
        "written as lines and arcs where it is exact, certified cubic Béziers where it is "
        "a pen's copy along a curved piece, certified polylines elsewhere.",
    )
    _add_region_file_options(stroke, required=True,
                             suffixes=".svg, .dxf, .geojson (the region) or .png (a picture)")
    stroke.add_argument("--window", nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                        help="rectangle with rational corners (default: the whole stroke)")

    font = sub.add_parser(
        "font", parents=computing,
        help="a TrueType font with its glyphs offset or stroked by a pen",
        description="Every chosen glyph of FONT ⊕ the filled PEN (--filled, the default: a "
        "bolder face) or its contours stroked with it (--stroke), certified, written as a "
        "new TrueType font (.ttf: lines, arcs and cubics as quadratics, cu2qu's error "
        "bounded) or OpenType CFF font (.otf: the cubics as they are), certified polylines "
        "as lines, in the font's units, advance widths kept, the pen and the bound in the "
        "name table.",
    )
    font.add_argument("font", help="a TrueType font file (.ttf)")
    font.add_argument("--pen", required=True,
                      help='the pen in em units, e.g. "cos(t)/50, sin(t)/50"')
    kind = font.add_mutually_exclusive_group()
    kind.add_argument("--filled", action="store_true", help="glyph ⊕ pen (the default)")
    kind.add_argument("--stroke", action="store_true",
                      help="the glyph's contours stroked with the pen")
    font.add_argument("--chars", default="abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                      "0123456789", help="the characters to write (default: letters and "
                      "digits)")
    font.add_argument("--tol", type=_positive_number("the tolerance"), default=1e-6,
                      help="approximation tolerance of curved boundaries, em (default 1e-6)")
    font.add_argument("--out", required=True,
                      help="the new font: .ttf (TrueType quadratics) or .otf (CFF cubics)")
    where = font.add_mutually_exclusive_group()
    where.add_argument("--workers", type=_integer_at_least(1, "the workers"), default=None,
                       help="compute the glyphs on a local Dask cluster of N processes")
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT", default=None,
                       help="compute the glyphs on a running Dask cluster")
    font.set_defaults(handler=_cmd_font)

    off = sub.add_parser(
        "offset", parents=computing,
        help="offsets of a curve at distance D (curve ⊕ circle of radius D)",
        description="The untrimmed offsets (envelope of curve ⊕ circle of radius D), their "
        "sides, characteristic points, and the trimmed offset (the boundary); --out writes "
        "the trimmed offset's region (the tube; with --filled the shape grown by D, whose "
        "boundary is the outer offset) or its picture (.png).",
    )
    off.add_argument("curve", nargs="?", help='curve, e.g. "t, t^2" or "polygon(0 0, 4 0, '
                     '4 1, 0 1)" (none with --glyph or --svg)')
    off.add_argument("d", help="offset distance (exact positive rational)")
    _add_shape_options(off)
    _add_region_file_options(off, required=False,
                             suffixes=".svg, .dxf, .geojson (the region) or .png (a picture)")
    _add_output_options(off, window=True, window_help="rectangle with rational corners "
                        "(default: one holding the whole offset of a closed curve)")
    off.set_defaults(handler=_cmd_offset)

    degree = _add_pair_command(
        sub, computing, "degree", _cmd_degree, point=True,
        help="covering degree at a point (exit 3 on the envelope)",
        description="How many pairs (u, v) have alpha(u) + beta(v) = (X, Y): an exact count. "
        "Exit status 3 if the point lies on the envelope. With --filled: whether the point "
        "is in the sum of the filled shapes (a collision test), exit 3 only on its boundary.",
    )
    degree.add_argument("--window", nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                        help=argparse.SUPPRESS)
    degree.add_argument("--json", action="store_true",
                        help='print {"degree": N} ({"degree": N, "in_region": B} with --filled)')

    batch = sub.add_parser(
        "batch", parents=[common],
        help="run a file of jobs (JSON lines) on a Dask cluster",
        description="Run every job of JOBS (one JSON object per line: a, b or distance, op, "
        "window, compute, limits) as a Dask task, on an embedded local cluster or on "
        "--scheduler; results go to --out as JSON lines as they arrive (see "
        "docs/design.md). Needs the 'batch' extra.",
    )
    batch.add_argument("jobs", help="the jobs file (JSON lines)")
    batch.add_argument("--out", required=True, help="the results file (JSON lines)")
    batch.add_argument("--workers", type=_integer_at_least(1, "the number of workers"),
                       default=None, help="worker processes of the local cluster "
                       "(default: the number of cores)")
    batch.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                       help="run on an existing Dask cluster instead of a local one")
    batch.add_argument("--memory-limit", default="auto",
                       help="memory limit per local worker, e.g. 2GiB (default: auto, the "
                       "machine's memory shared by the workers)")
    batch.add_argument("--resume", action="store_true",
                       help="skip the jobs whose results are already in --out")
    batch.set_defaults(handler=_cmd_batch)

    example = sub.add_parser(
        "example",
        parents=computing,
        help="run one of the paper's examples (" + ", ".join(EXAMPLES) + ")",
        description="Run one of the paper's examples: " + "; ".join(
            f"{k}: {e.title}" for k, e in EXAMPLES.items()),
    )
    example.add_argument("name", help="example name: " + ", ".join(EXAMPLES))
    _add_output_options(example, window=False)
    example.set_defaults(handler=_cmd_example)
    return parser


def _add_pair_command(sub, parents: list[argparse.ArgumentParser], name: str, handler: Handler,
                      *, point: bool = False, **texts: str) -> argparse.ArgumentParser:
    """A subcommand taking two curve specs A and B (and a point X Y if ``point``)."""
    p = sub.add_parser(name, parents=parents, **texts)
    if point:  # one list: argparse cannot split "A [B] X Y" around options by itself
        p.add_argument("operands", nargs="+", metavar="A [B] X Y",
                       help="the curves (B alone with --glyph or --svg) and the point's "
                       "exact rational coordinates")
    else:
        p.add_argument("a", help='first curve, e.g. "cos(t), sin(t)" (pieces joined by '
                       '"|", the contours of a shape by "&")')
        p.add_argument("b", nargs="?", help='second curve, e.g. "t, t^4" (the only one '
                       "with --glyph or --svg)")
    _add_shape_options(p)
    p.add_argument("--product", action="store_true",
                   help="the Minkowski product A ⊗ B (complex multiplication, paper §8) "
                   "instead of the sum")
    p.add_argument("--reflect-b", action="store_true",
                   help="use -B, the point reflection of B: a robot's configuration-space "
                   "obstacle is obstacle ⊕ (-robot) (A the obstacle, B the robot)")
    p.set_defaults(handler=handler)
    return p


def _add_shape_options(p: argparse.ArgumentParser) -> None:
    """The first operand from a file, and the filled shapes (pair commands, ``offset``)."""
    p.add_argument("--glyph", metavar="FONT:CHAR",
                   help="the first operand: the contours of a character in a TrueType or "
                   "OpenType font (em scaled to 1)")
    p.add_argument("--svg", metavar="FILE[#ID]",
                   help="the first operand: the paths (arcs too), rectangles (rounded too), "
                   "polygons, circles and ellipses of an SVG file (or of its element ID), "
                   "exactly, upright as a viewer shows them (SVG's y down read as y up)")
    p.add_argument("--filled", action="store_true",
                   help="the sum of the regions the contours bound (the region, its "
                   "boundary, 'in_region' of the faces); the faces' degrees are the "
                   "curves', or none where the sweep keeps only the pairs that can bound "
                   "the filled sum (polygons, quadratic outlines, conic pens)")
    p.add_argument("--fill-rule", choices=FILL_RULES, default="nonzero",
                   help="how contours bound a region with --filled (default nonzero)")


def _add_region_file_options(p: argparse.ArgumentParser, *, required: bool,
                             suffixes: str) -> None:
    """``--out`` with the region's tolerance, internal arcs and DXF units."""
    p.add_argument("--out", required=required, help=f"output file, {suffixes}")
    p.add_argument("--internal", action="store_true",
                   help="write the internal arcs too (SVG group, DXF layer INTERNAL)")
    p.add_argument("--tol", type=_positive_number("the tolerance"), default=None,
                   help="approximation tolerance of the boundary (default 1e-6 for a region "
                   "file, a quarter of a pixel for a picture)")
    p.add_argument("--units", default="unitless",
                   help="a DXF's drawing units, $INSUNITS: mm, cm, m, um, in or ft "
                   "(default unitless: the coordinates in no unit of their own)")
    p.add_argument("--boundary", choices=("curves", "polyline"), default=None,
                   help="the boundary as exact lines and circular arcs where it is exact, "
                   "certified cubic Béziers along curved pieces (a translate, a pen's "
                   "copy), certified polylines elsewhere (curves, the default: DXF LINE, "
                   "ARC and SPLINE; SVG L, A and C) or as certified polylines only (what "
                   "this tool reads back exactly: an SVG arc between rounded ends has an "
                   "irrational centre)")
    p.add_argument("--polyline", dest="boundary", action="store_const", const="polyline",
                   help="the same as --boundary polyline: dense certified polylines")


def _positive_number(what: str, unit: str = "number") -> Callable[[str], float]:
    """An argparse type: a positive, finite float (``--timeout``, ``--tol``); ``what`` and
    ``unit`` name it in the messages (a NaN, an infinity or 0 reached the computation).

    >>> _positive_number("the time limit", "number of seconds")("0.5")
    0.5
    """

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a {unit}: {text.strip()!r}") from None
        if not (math.isfinite(value) and value > 0):
            raise argparse.ArgumentTypeError(
                f"{what} must be a positive {unit}, not {text.strip()!r}")
        return value

    return parse


def _integer_at_least(minimum: int, what: str,
                      maximum: int | None = None) -> Callable[[str], int]:
    """An argparse type: an integer >= ``minimum`` (and <= ``maximum`` if given).

    >>> _integer_at_least(0, "the digits", 1000)("12")
    12
    """

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:  # also past Python's 4300 digits: not an integer we read
            raise argparse.ArgumentTypeError(f"not an integer: {text.strip()[:40]!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"{what} must be at least {minimum}, not {value}")
        if maximum is not None and value > maximum:
            raise argparse.ArgumentTypeError(f"{what} must be at most {maximum}, not {value}")
        return value

    return parse


def _add_limit_options(p: argparse.ArgumentParser, *, default: object) -> None:
    """--timeout, --prec-cap and --max-degree (global, and again on each computing command)."""
    p.add_argument("--timeout", type=_positive_number("the time limit", "number of seconds"),
                   default=default, metavar="SECONDS",
                   help="stop with an error (exit 2) once the computation has run this long "
                   "(checked between exact steps; default: no limit)")
    p.add_argument("--prec-cap", type=_integer_at_least(MIN_PREC_CAP, "the precision cap"),
                   default=default, metavar="BITS",
                   help=f"highest arb precision tried before giving up with exit 4 "
                   f"(default {DEFAULT_PREC_CAP}, at least {MIN_PREC_CAP})")
    p.add_argument("--max-degree", type=_integer_at_least(1, "the degree limit"),
                   default=default, metavar="N",
                   help=f"refuse curves whose rational parameterization has degree above N "
                   f"(default {MAX_CURVE_DEGREE}; eliminations grow like the product of the "
                   "degrees)")


def _add_output_options(p: argparse.ArgumentParser, *, window: bool,
                        window_help: str = "rectangle with rational corners (default: the "
                        "whole envelope of two closed curves)") -> None:
    if window:
        p.add_argument("--window", nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                       help=window_help)
    p.add_argument("--json", action="store_true",
                   help="print the JSON documented in docs/design.md")
    p.add_argument("--digits", type=_integer_at_least(0, "the digits", MAX_PRINTED_DIGITS),
                   default=12, help="width of the printed enclosures: 10^-DIGITS (default 12, "
                   f"at most {MAX_PRINTED_DIGITS})")


def _run(handler: Handler, args: argparse.Namespace) -> int:
    """Run a handler under the --timeout limit; map typed errors to exit codes and
    one-line messages on stderr."""
    try:
        with time_limit(getattr(args, "timeout", None)):
            return handler(args)
    except MinkowskiError as exc:
        if args.debug:
            raise
        print(f"error: {exc}", file=sys.stderr)
        if exc.hint:
            print(f"hint: {exc.hint}", file=sys.stderr)
        return exc.exit_code
    except BrokenPipeError:  # the reader of stdout stopped (| head): say nothing more,
        # and exit 1 as rich does for its tables (Python's recipe for SIGPIPE)
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except Exception as exc:
        if args.debug:
            raise
        if isinstance(exc, OSError) and exc.filename is not None:
            # a file the user named that cannot be read or written: bad input, not a bug
            print(f"error: cannot use {exc.filename}: {exc.strerror}", file=sys.stderr)
            return InputError.exit_code
        # a bug, not a user mistake: say so, keep the trace for --debug
        print(f"internal error: {type(exc).__name__}: {exc} (rerun with --debug)", file=sys.stderr)
        return 1


def _protect_negative_numbers(argv: list[str]) -> list[str]:
    """argparse takes "-1/4" for an option; a leading space keeps numbers positional.

    >>> _protect_negative_numbers(["--window", "-1/4", "1/4"])
    ['--window', ' -1/4', '1/4']
    """
    return [f" {a}" if len(a) > 1 and a[0] == "-" and (a[1].isdigit() or a[1] == ".") else a
            for a in argv]


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``minkowski-exact``; returns the exit status.

    >>> main(["--version"])
    minkowski-exact 0.1.0
    0
    """
    parser = build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        args, extra = parser.parse_known_args(_protect_negative_numbers(argv))
        # "degree A B --product X Y": argparse ends a positional list at an option; the
        # rest of the operands come back unrecognized and are put after the first part.
        if extra and hasattr(args, "operands") and not any(e.startswith("-") for e in extra):
            args.operands += extra
        elif extra:
            parser.error(f"unrecognized arguments: {' '.join(extra)}")
    except SystemExit as exc:  # --help, --version and usage errors (status 2)
        return exc.code if isinstance(exc.code, int) else 2
    return _run(args.handler, args)


if __name__ == "__main__":
    raise SystemExit(main())
