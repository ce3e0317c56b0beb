"""Peer 3: polygonal approximation (paper Remark 1 and Fig. 5), with shapely.

Both curves are sampled at parameter step Δt (a closed curve over one period, an open
one over the given parameter range, which reaches far outside the window).
The polygonal sum A ⊕ B of two polylines is the union of the parallelograms
e_i ⊕ f_j of their segment pairs (shapely ``union_all``, clipped to the window): its
components and holes in the window are compared with ours (components of the union of
the faces of non-zero degree; faces of degree 0). A finer check: the polygonal covering
degree (number of parallelograms holding a point) at the sample point of each of our faces
against our certified degree — "faces_wrong_degree" counts the disagreements. (The
polygonal convolution curve itself is no fair comparison: at every vertex where the
tangents are antiparallel it makes a small zig-zag loop.)
"""

from __future__ import annotations

import math
import time

import numpy as np

try:
    import shapely
    from shapely.geometry import box
except ImportError:  # pragma: no cover - the runner reports the skip
    shapely = None

STEPS = (0.2, 0.1, 0.05, 0.02)


def sample(xexpr: str, yexpr: str, rng: tuple[float, float], dt: float, closed: bool) -> np.ndarray:
    env = {"t": None, "cos": np.cos, "sin": np.sin, "pi": math.pi}
    a, b = rng
    n = max(3, round((b - a) / dt))
    t = np.linspace(a, b, n, endpoint=not closed)
    env["t"] = t
    xs = eval(xexpr.replace("^", "**"), {"__builtins__": {}}, env) * np.ones_like(t)
    ys = eval(yexpr.replace("^", "**"), {"__builtins__": {}}, env) * np.ones_like(t)
    pts = np.column_stack([xs, ys])
    return np.vstack([pts, pts[:1]]) if closed else pts


def _pairs(p: np.ndarray, q: np.ndarray):
    """Origins and edge vectors of all segment pairs: parallelogram p_i + q_j + s e_i + t f_j."""
    e, f = np.diff(p, axis=0), np.diff(q, axis=0)
    origin = p[:-1, None, :] + q[None, :-1, :]
    return origin.reshape(-1, 2), np.repeat(e, len(f), axis=0), np.tile(f, (len(e), 1))


def degree_at(origin, e, f, z) -> int:
    """Covering degree of the polygonal sum at z: the number of pairs (s, t) in [0, 1]²
    with p_i + q_j + s e_i + t f_j = z (each parallelogram maps a segment pair onto itself)."""
    det = e[:, 0] * f[:, 1] - e[:, 1] * f[:, 0]
    ok = np.abs(det) > 1e-300
    r = np.asarray(z, float) - origin
    s = (r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0]) / np.where(ok, det, 1)
    t = (e[:, 0] * r[:, 1] - e[:, 1] * r[:, 0]) / np.where(ok, det, 1)
    return int(np.count_nonzero(ok & (s >= 0) & (s <= 1) & (t >= 0) & (t <= 1)))


def set_topology(origin, e, f, window) -> tuple[int, int]:
    """(components, holes) of (A ⊕ B) ∩ window: shapely union of the parallelograms."""
    x0, x1, y0, y1 = window
    corners = np.stack([origin, origin + e, origin + e + f, origin + f], axis=1)
    keep = ~((corners[:, :, 0].max(1) < x0) | (corners[:, :, 0].min(1) > x1)
             | (corners[:, :, 1].max(1) < y0) | (corners[:, :, 1].min(1) > y1))
    polys = shapely.polygons(corners[keep])
    polys = polys[shapely.area(polys) > 0]
    region = shapely.union_all(polys).intersection(box(x0, y0, x1, y1))
    parts = list(getattr(region, "geoms", [region])) if not region.is_empty else []
    parts = [g for g in parts if g.geom_type == "Polygon"]
    return len(parts), sum(len(g.interiors) for g in parts)


def run(sample_spec: dict, window: tuple[float, ...], dt: float, faces: list) -> dict:
    """faces: [(sample_x, sample_y, our_degree)] of our faces inside the window."""
    t0 = time.perf_counter()
    pa = sample(*sample_spec["a"][:2], sample_spec["a"][2], dt, closed=_is_closed(sample_spec["a"]))
    pb = sample(*sample_spec["b"][:2], sample_spec["b"][2], dt, closed=_is_closed(sample_spec["b"]))
    origin, e, f = _pairs(pa, pb)
    comps, holes = set_topology(origin, e, f, window)
    t1 = time.perf_counter()
    degrees = [degree_at(origin, e, f, (fx, fy)) for fx, fy, _ in faces]
    t2 = time.perf_counter()
    wrong = sum(1 for d, (_, _, ours) in zip(degrees, faces, strict=True) if d != ours)
    return {"dt": dt, "vertices": [len(pa), len(pb)], "time_s": t1 - t0,
            "degree_check_s": t2 - t1, "components": comps, "holes": holes,
            "degrees": degrees, "faces_wrong_degree": wrong}


def _is_closed(spec) -> bool:
    a, b = spec[2]
    return abs((b - a) - 2 * math.pi) < 1e-12
