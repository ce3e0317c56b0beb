"""Command line of minkowski_exact (``minkowski-exact``).

One function per subcommand (``_cmd_<name>``), registered in :func:`build_parser`; every
handler runs inside :func:`_run`, which turns a :class:`MinkowskiError` into its exit status
and a one-line ``error: ...`` (plus ``hint: ...``) on stderr, with a traceback only under
``--debug``.

>>> main(["curve", "t, t^2"])  # doctest: +ELLIPSIS
x(t) = t
...
0
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from collections.abc import Callable
from typing import Any

import sympy
from flint import arb
from rich.console import Console
from rich.table import Table

from minkowski_exact import __version__
from minkowski_exact.analysis import minkowski_sum, offset
from minkowski_exact.curves import Curve, to_fmpq
from minkowski_exact.envelope import Envelope
from minkowski_exact.errors import CurveSpecError, MinkowskiError
from minkowski_exact.examples import EXAMPLES

__all__ = ["build_parser", "curve_summary", "main"]

Handler = Callable[[argparse.Namespace], int]


def curve_summary(curve: Curve) -> dict[str, Any]:
    """Everything ``curve`` reports, as JSON-ready values (exact numbers as strings).

    >>> curve_summary(Curve.circle())["point_at_infinity"]
    ['-1', '0']
    """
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
    curve = Curve.parse(args.spec)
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
    stage is always shown, repeats of one stage at most once a second."""
    start = time.monotonic()
    last = {"at": 0.0, "stage": ""}

    def report(message: str) -> None:
        now = time.monotonic()
        stage = message.split(":")[0]
        if now - start >= 1.0 and (stage != last["stage"] or now - last["at"] >= 1.0):
            print(f"[{now - start:6.1f} s] {message} ...", file=sys.stderr, flush=True)
            last.update(at=now, stage=stage)

    return report


def _print_points(env: Envelope, args: argparse.Namespace, title: str | None = None) -> int:
    """Shared output of ``points`` and ``example``: a rich table or the JSON contract."""
    points = env.characteristic_points()
    if args.json:
        payload = {
            "window": [str(w) for w in env.window],
            "points": [p.to_json(args.digits) for p in points],
        }
        print(json.dumps(payload, indent=2))
        return 0
    window = ", ".join(str(w) for w in env.window)
    table = Table(title=title or f"characteristic points in [{window}]")
    for column in ("#", "kind", "x", "y", "u", "v"):
        table.add_column(column, justify="right" if column == "#" else "left")
    digits = min(args.digits, 6)  # the table is for reading; --json has the enclosures
    for i, p in enumerate(points, 1):
        kind = p.kind + (f" (+{', '.join(p.also)})" if p.also else "")
        params = [pre.parameter_text(digits) for pre in p.preimages]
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
    env = minkowski_sum(args.a, args.b, args.window, progress=_progress_printer())
    return _print_points(env, args)


def _cmd_graph(args: argparse.Namespace) -> int:
    """``graph A B [--window ...] [--json]``: the planar graph, its faces and degrees."""
    analysis = minkowski_sum(args.a, args.b, args.window, progress=_progress_printer())
    doc = analysis.graph_json(args.digits)
    if args.json:
        print(json.dumps(doc, indent=2))
        return 0
    boundary = sum(1 for e in doc["edges"] if e["boundary"])
    print(f"window [{', '.join(doc['window'])}]: {len(doc['vertices'])} vertices on "
          f"{len(analysis.sweep.lines)} critical lines, {len(doc['edges'])} monotone arcs "
          f"({boundary} on the boundary), {len(doc['faces'])} faces")
    table = Table(title="faces (degree = covering degree; certified twice)")
    for column in ("face", "degree", "sample point", "arcs"):
        table.add_column(column)
    for f in doc["faces"]:
        arcs = sum(1 for e in doc["edges"] if f["id"] in (e["face_below"], e["face_above"]))
        label = "outside the window" if f["unbounded"] else ", ".join(f["sample"])
        degree = "-" if f["degree"] is None else str(f["degree"])
        table.add_row(str(f["id"]), degree, label, str(arcs))
    Console().print(table)
    return 0


def _cmd_plot(args: argparse.Namespace) -> int:
    """``plot A B --out FILE.(png|svg) [--window ...] [--internal] [--tol T]``."""
    if not args.out.lower().endswith((".png", ".svg")):
        raise CurveSpecError("--out must name a .png or .svg file")
    analysis = minkowski_sum(args.a, args.b, args.window, progress=_progress_printer())
    path = analysis.plot(args.out, tol=args.tol, internal=args.internal,
                         title=f"({args.a}) ⊕ ({args.b})")
    print(f"wrote {path}")
    return 0


def _cmd_offset(args: argparse.Namespace) -> int:
    """``offset CURVE D [--window ...] [--json]``: the offsets at distance D (curve ⊕ circle)."""
    analysis = offset(args.curve, args.d, args.window, progress=_progress_printer())
    arcs = [{"id": a.id, "side": "left" if analysis.side(a) > 0 else "right",
             "trimmed": analysis.degrees.is_boundary(a)} for a in analysis.edges()]
    if args.json:
        doc = analysis.graph_json(args.digits)
        for edge, info in zip(doc["edges"], arcs, strict=True):
            edge["side"] = info["side"]
        doc["points"] = [p.to_json(args.digits) for p in analysis.characteristic_points()]
        print(json.dumps(doc, indent=2))
        return 0
    _print_points(analysis, args, title=f"offset at distance {args.d}: characteristic points")
    for side in ("left", "right"):
        kept = sum(1 for a in arcs if a["side"] == side and a["trimmed"])
        total = sum(1 for a in arcs if a["side"] == side)
        print(f"{side} offset: {total} monotone arcs untrimmed, {kept} kept by the trimming")
    return 0


def _cmd_degree(args: argparse.Namespace) -> int:
    """``degree A B X Y [--json]``: the covering degree at a rational point (exit 3 on Γ)."""
    a, b = Curve.parse(args.a), Curve.parse(args.b)
    x, y = (to_fmpq(v) for v in (args.x, args.y))
    # The count needs no window; one around the point keeps unbounded envelopes legal.
    window = args.window or (x - 1, x + 1, y - 1, y + 1)
    degree = minkowski_sum(a, b, window).degree_at((x, y))
    print(json.dumps({"degree": degree}) if args.json else f"degree at ({x}, {y}): {degree}")
    return 0


def _cmd_example(args: argparse.Namespace) -> int:
    """``example NAME``: run one of the paper's examples and print its table."""
    ex = EXAMPLES.get(args.name)
    if ex is None:
        raise CurveSpecError(f"unknown example {args.name!r}; known: {', '.join(EXAMPLES)}")
    env = minkowski_sum(ex.a, ex.b, ex.window, progress=_progress_printer())
    if not args.json:
        print(f"{ex.title}\n  A = {ex.a}\n  B = {ex.b}")
    return _print_points(env, args)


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
    # Subcommands accept --debug too; SUPPRESS keeps them from resetting the global flag.
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument(
        "--debug", action="store_true", default=argparse.SUPPRESS, help="show tracebacks of errors"
    )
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
        sub, common, "points", _cmd_points,
        help="certified characteristic points of the envelope of A ⊕ B",
        description="Turning points, cusps, inflections, self-intersections and border "
        "points of the Minkowski sum envelope, each certified (paper §5).",
    )
    _add_output_options(points, window=True)

    graph = _add_pair_command(
        sub, common, "graph", _cmd_graph,
        help="planar graph isotopic to the envelope, face degrees and boundary",
        description="The curve description graph of the envelope in the window (paper §6), "
        "every face's covering degree (crossing rule and exact count) and the boundary "
        "arcs (paper §7).",
    )
    _add_output_options(graph, window=True)

    plot = _add_pair_command(
        sub, common, "plot", _cmd_plot,
        help="picture of the faces (by degree), boundary, internal arcs and points",
        description="Draw the Minkowski sum in the window: faces filled by covering degree, "
        "the boundary solid, internal envelope arcs dashed (with --internal), and the "
        "characteristic points marked as in the paper's Fig. 7.",
    )
    plot.add_argument("--out", required=True, help="output file, .png or .svg")
    plot.add_argument("--window", nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                      help="rectangle with rational corners")
    plot.add_argument("--internal", action="store_true", help="draw the internal arcs too")
    plot.add_argument("--tol", type=float, default=None,
                      help="approximation tolerance (default: 1e-4 of the window diagonal)")

    off = sub.add_parser(
        "offset", parents=[common],
        help="offsets of a curve at distance D (curve ⊕ circle of radius D)",
        description="The untrimmed offsets (envelope of curve ⊕ circle of radius D), their "
        "sides, characteristic points, and the trimmed offset (the boundary).",
    )
    off.add_argument("curve", help='curve, e.g. "t, t^2"')
    off.add_argument("d", help="offset distance (exact positive rational)")
    _add_output_options(off, window=True)
    off.set_defaults(handler=_cmd_offset)

    degree = _add_pair_command(
        sub, common, "degree", _cmd_degree,
        help="covering degree at a point (exit 3 on the envelope)",
        description="How many pairs (u, v) have alpha(u) + beta(v) = (X, Y): an exact count. "
        "Exit status 3 if the point lies on the envelope.",
    )
    degree.add_argument("x", help="x of the point (exact rational, e.g. 1/3 or 0.25)")
    degree.add_argument("y", help="y of the point")
    degree.add_argument("--window", nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                        help=argparse.SUPPRESS)
    degree.add_argument("--json", action="store_true", help='print {"degree": N}')

    example = sub.add_parser(
        "example",
        parents=[common],
        help="run one of the paper's examples (" + ", ".join(EXAMPLES) + ")",
        description="Run one of the paper's examples: " + "; ".join(
            f"{k}: {e.title}" for k, e in EXAMPLES.items()),
    )
    example.add_argument("name", help="example name: " + ", ".join(EXAMPLES))
    _add_output_options(example, window=False)
    example.set_defaults(handler=_cmd_example)
    return parser


def _add_pair_command(sub, common: argparse.ArgumentParser, name: str, handler: Handler,
                      **texts: str) -> argparse.ArgumentParser:
    """A subcommand taking two curve specs A and B."""
    p = sub.add_parser(name, parents=[common], **texts)
    p.add_argument("a", help='first curve, e.g. "cos(t), sin(t)"')
    p.add_argument("b", help='second curve, e.g. "t, t^4"')
    p.set_defaults(handler=handler)
    return p


def _add_output_options(p: argparse.ArgumentParser, *, window: bool) -> None:
    if window:
        p.add_argument("--window", nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                       help="rectangle with rational corners (default: whole envelope of "
                       "two closed curves)")
    p.add_argument("--json", action="store_true", help="print the JSON of DESIGN.md")
    p.add_argument("--digits", type=int, default=12,
                   help="width of the printed enclosures: 10^-DIGITS (default 12)")


def _run(handler: Handler, args: argparse.Namespace) -> int:
    """Run a handler; map typed errors to exit codes and one-line messages on stderr."""
    try:
        return handler(args)
    except MinkowskiError as exc:
        if args.debug:
            raise
        print(f"error: {exc}", file=sys.stderr)
        if exc.hint:
            print(f"hint: {exc.hint}", file=sys.stderr)
        return exc.exit_code
    except Exception as exc:  # a bug, not a user mistake: say so, keep the trace for --debug
        if args.debug:
            raise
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
        args = parser.parse_args(_protect_negative_numbers(argv))
    except SystemExit as exc:  # --help, --version and usage errors (status 2)
        return exc.code if isinstance(exc.code, int) else 2
    return _run(args.handler, args)


if __name__ == "__main__":
    raise SystemExit(main())
