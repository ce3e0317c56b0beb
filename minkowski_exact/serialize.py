"""Every JSON form of the command line and the API, in one place (see ``docs/design.md``).

* a characteristic point: ``{"kind", "x": [lo, hi], "y": [lo, hi], "params": [[u_lo,
  u_hi, v_lo, v_hi], ...], "pairs": [{"u": {"chart", "value", "angle"}, "v": ...}, ...],
  "also": [...]}`` (``also`` only when non-empty, ``angle`` for trigonometric curves);
* ``points --json``: ``{"window": [...], "points": [...]}``;
* ``graph --json``: ``{"window", "vertices", "edges", "faces"}``, each edge with its sample,
  ``y_direction``, the degrees and faces on both sides and whether it is on the boundary.

Decimal enclosures are outward-rounded: the exact value lies between the two strings.

>>> from minkowski_exact.analysis import minkowski_sum
>>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
>>> doc = graph_document(s.degrees, 6)
>>> len(doc["edges"]), [f["degree"] for f in doc["faces"]]
(12, [0, 2, 0, 0])
>>> point_json(s.characteristic_points()[0], 3)["x"]
['-1.5000', '-1.5000']
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import arb

from .algebra.polys import arb_prec, arb_to_fmpq_interval
from .algebra.real_algebraic import RealAlgebraic
from .degree import Degrees, Face, Membership
from .envelope import CharacteristicPoint, Preimage, Window, distinct_pairs
from .frame import IDENTITY, Rotation
from .sweep import Vertex

__all__ = ["MAX_PRINTED_DIGITS", "ball_strings", "faces_document", "graph_document",
           "named_pairs_json", "offset_document", "pairs_json", "point_json",
           "points_document", "side_name"]

#: The most decimals of a printed enclosure (``--digits``, a job's ``digits``): more would
#: pass Python's 4300-digit limit on str(int) (10**8 of them ran for minutes).
MAX_PRINTED_DIGITS = 1000


def ball_strings(b: arb, digits: int) -> tuple[str, str]:
    """Outward-rounded decimal strings of a ball's endpoints.

    >>> ball_strings(arb(1), 3)
    ('1.0000', '1.0000')
    """
    lo, hi = arb_to_fmpq_interval(b)
    return (RealAlgebraic.from_rational(lo).enclosure(digits)[0],
            RealAlgebraic.from_rational(hi).enclosure(digits)[1])


def pairs_json(pairs: Sequence[Preimage], digits: int) -> list[list[str]]:
    """``[u_lo, u_hi, v_lo, v_hi]`` decimal enclosures of generating pairs."""
    return [[*p.u.enclosure(digits), *p.v.enclosure(digits)] for p in pairs]


def named_pairs_json(pairs: Sequence[Preimage], digits: int) -> list[dict[str, Any]]:
    """Each generating pair as ``{"u": ..., "v": ...}``, a parameter as ``{"chart":
    name, "value": [lo, hi]}`` in its chart (``s`` = tan((t − m)/2) of a trigonometric
    curve, ``s_inf`` = −1/s at infinity, else the curve's own), with ``"angle": [lo, hi]``,
    the angle t in (−π, π], for a trigonometric curve (what the points table shows)."""
    def one(chart: Any, value: RealAlgebraic) -> dict[str, Any]:
        out: dict[str, Any] = {"chart": chart.label, "value": list(value.enclosure(digits))}
        if chart.curve.trig:
            # the ball of the interval the enclosure left (10^-(digits+3) wide): refining
            # further would change the number's state, and so later enclosures of it
            with arb_prec(4 * digits + 64):  # π and atan as fine as the digits printed
                angle = chart.curve.angle_ball(value.to_arb(), chart.at_infinity)
            out["angle"] = list(ball_strings(angle, digits))
        return out

    return [{"u": one(p.chart_a, p.u), "v": one(p.chart_b, p.v)} for p in pairs]


def point_json(point: CharacteristicPoint, digits: int = 12) -> dict[str, Any]:
    """The record of one characteristic point: kind, x/y enclosures, params (and the same
    pairs named, with their charts and angles: ``pairs``), also."""
    out: dict[str, Any] = {
        "kind": point.kind,
        "x": list(ball_strings(point.x, digits)),
        "y": list(ball_strings(point.y, digits)),
        "params": pairs_json(point.pairs, digits),
        "pairs": named_pairs_json(point.pairs, digits),
    }
    if point.also:
        out["also"] = list(point.also)
    return out


def points_document(window: Window, points: Sequence[CharacteristicPoint],
                    digits: int = 12) -> dict[str, Any]:
    """The ``points --json`` document."""
    return {"window": [str(w) for w in window],
            "points": [point_json(p, digits) for p in points]}


def graph_document(degrees: Degrees, digits: int = 12, frame: Rotation = IDENTITY,
                   filled: Membership | None = None) -> dict[str, Any]:
    """The ``graph --json`` document: vertices, edges (monotone arcs), faces.

    For a sum of filled shapes (``filled``: its faces), each face says whether it is
    ``"in_region"`` and an edge's ``"boundary"`` is the filled region's.

    When the sweep ran turned (``frame``, :mod:`minkowski_exact.frame`), coordinates are
    mapped back to the user's, an edge's sample x is a ball like its y, and the document
    says ``"frame": [c, s]``; "below"/"above" then refer to the sweep's axes.
    """
    sweep = degrees.sweep
    names = {vid: _vertex_name(vid) for vid in sweep.vertices}
    vertices = [_vertex_json(names[vid], v.mapped_back(frame), digits)
                for vid, v in sweep.vertices.items() if vid[0] == "p"]
    edges = []
    for arc in sweep.arcs:
        below, above = degrees.arc_faces(arc)
        sample = sweep.vertices[arc.sample]
        seen = sample.mapped_back(frame)
        x: Any = str(arc.sample_x) if frame.is_identity else list(ball_strings(seen.x, digits))
        edges.append({
            "id": arc.id,
            "source": names[arc.left],
            "target": names[arc.right],
            "sample": {"x": x, "y": list(ball_strings(seen.y, digits)),
                       "params": pairs_json(distinct_pairs(sample.preimages), digits)},
            "y_direction": arc.y_direction,
            "degree_below": below.degree,
            "degree_above": above.degree,
            "face_below": below.id,
            "face_above": above.id,
            "boundary": (filled or degrees.membership).is_boundary(arc),
        })
    faces = faces_document([f.mapped_back(frame) for f in degrees.faces])
    if filled is not None:
        for face in faces:
            face["in_region"] = filled.inside[face["id"]]
    doc = {"window": [str(w) for w in sweep.envelope.window.user_box(frame)],
           "vertices": vertices, "edges": edges, "faces": faces}
    if not frame.is_identity:
        doc["frame"] = [str(frame.c), str(frame.s)]
    return doc


def faces_document(faces: Sequence[Face]) -> list[dict[str, Any]]:
    """The ``faces`` of ``graph --json``: id, degree, unbounded, rational sample."""
    return [{"id": f.id, "degree": f.degree, "unbounded": f.unbounded,
             "sample": None if f.sample is None else [str(c) for c in f.sample]}
            for f in faces]


def offset_document(degrees: Degrees, sides: Sequence[int],
                    points: Sequence[CharacteristicPoint], digits: int = 12,
                    frame: Rotation = IDENTITY) -> dict[str, Any]:
    """The ``offset --json`` document: the graph document, each edge with the ``side`` of
    the curve it offsets (``sides[k]`` of edge k: :func:`side_name`), and the
    characteristic points."""
    doc = graph_document(degrees, digits, frame)
    for edge, side in zip(doc["edges"], sides, strict=True):
        edge["side"] = side_name(side)
    doc["points"] = [point_json(p, digits) for p in points]
    return doc


def side_name(side: int) -> str:
    """The JSON name of an offset arc's side (:meth:`OffsetAnalysis.side`): ``left``,
    ``right``, or ``neither`` for an end cap or a corner's copy.

    >>> [side_name(s) for s in (1, -1, 0)]
    ['left', 'right', 'neither']
    """
    return "left" if side > 0 else "right" if side < 0 else "neither"


def _vertex_name(vid: tuple) -> str:
    return f"{vid[0]}{vid[1]}" if vid[0] == "c" else f"{vid[0]}{vid[1]}.{vid[2]}"


def _vertex_json(name: str, v: Vertex, digits: int) -> dict[str, Any]:
    out: dict[str, Any] = {"id": name, "kind": v.kind, "x": list(ball_strings(v.x, digits)),
                           "y": list(ball_strings(v.y, digits)),
                           "params": pairs_json(distinct_pairs(v.preimages), digits)}
    if v.also:
        out["also"] = list(v.also)
    return out
