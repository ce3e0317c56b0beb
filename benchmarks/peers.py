"""Peer 1: CGAL 5.5's certified topology of one implicit curve (``benchmarks/cgal_peer``).

The peer is the project's own C++ program ``benchmarks/cgal_peer/curve_topology.cpp``
(CGAL's ``Curve_analysis_2`` for mode ``ca``, ``Arrangement_2`` with
``Arr_algebraic_segment_traits_2`` for mode ``arr``, CORE integers). :func:`build` compiles
it with ``benchmarks/cgal_peer/build.sh`` into a cache directory outside the repository
(``~/.cache/minkowski_exact/peers/cgal_peer/<hash of the sources and compiler>``) once, and
reuses the binary while the sources are unchanged. If the Debian headers (libcgal-dev,
libgmp-dev, libmpfr-dev, libmpfi-dev, libboost-dev) or g++ are missing it returns a note
saying which packages are missing instead; this module never installs anything.

The same build makes ``polygon_sum`` (``cgal_peer/polygon_sum.cpp``: CGAL's exact
``minkowski_sum_2`` of two polygons), the peer of the polygon group
(:mod:`benchmarks.polygon_sums`), and ``polygon_offset`` (``cgal_peer/polygon_offset.cpp``:
CGAL's ``approximated_offset_2`` / ``approximated_inset_2`` of a polygon by a radius) and
``polygon_exact_offset`` (``cgal_peer/polygon_exact_offset.cpp``: its exact
``offset_polygon_2`` / ``inset_polygon_2`` over CORE), the peers of the shapes group
(:mod:`benchmarks.shapes`); all read ``cgal_peer/polygon_input.h``.

Input format of the curve peer: ``#`` comment lines, then lines ``i j c`` for c·x^i·y^j.
Its report contains ``TIME compute <seconds> s`` (curve construction -> certified topology,
parsing excluded), which is what we time; one fresh process per run.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import statistics
import subprocess
import tempfile
from pathlib import Path

PEER_SRC = Path(__file__).resolve().parent / "cgal_peer"
SOURCES = ("build.sh", "curve_topology.cpp", "polygon_input.h", "polygon_sum.cpp",
           "polygon_offset.cpp", "polygon_exact_offset.cpp")  # everything the build reads
CACHE = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "minkowski_exact" / "peers"
INCLUDE = Path("/usr/include")
HEADERS = {  # Debian package -> a header it installs, relative to /usr/include
    "libcgal-dev": "CGAL/version.h",
    "libgmp-dev": "gmp.h",
    "libmpfr-dev": "mpfr.h",
    "libmpfi-dev": "mpfi.h",
    "libboost-dev": "boost/version.hpp",
}
VARIANT = "core"  # CORE::BigInt integers (build.sh also knows "gmp": CGAL::Gmpz + MPFI)
BINARY = f"curve_topology_{VARIANT}"
POLYGON_BINARY = "polygon_sum"  # CGAL's minkowski_sum_2: the polygon group's peer
OFFSET_BINARY = "polygon_offset"  # CGAL's approximated_offset_2: the shapes group's peer
EXACT_OFFSET_BINARY = "polygon_exact_offset"  # its exact offset_polygon_2 over CORE
BINARIES = (BINARY, POLYGON_BINARY, OFFSET_BINARY, EXACT_OFFSET_BINARY)
MODES = ("ca", "arr")


def write_poly(F, path: Path, comment: str) -> None:
    """Write F(x, y) (fmpz_mpoly in x, y, u, v; only x, y occur) in the peer's format."""
    lines = [f"# {comment}"]
    for exps, c in sorted(F.to_dict().items()):
        if any(exps[2:]):
            raise ValueError("the implicit equation must not involve u, v")
        lines.append(f"{exps[0]} {exps[1]} {int(c)}")
    path.write_text("\n".join(lines) + "\n")


def _missing_packages(cxx: str) -> list[str]:
    """Debian packages whose header (or compiler) is absent.

    A header counts in /usr/include or in a multiarch directory below it (gmp.h lives in
    /usr/include/x86_64-linux-gnu); a mere file of the same name elsewhere does not
    (CGAL ships its own CGAL/gmp.h, linux-libc-dev a linux/version.h).
    """
    missing = [pkg for pkg, h in HEADERS.items()
               if not (INCLUDE / h).exists()
               and not any(INCLUDE.glob(f"*-linux-gnu*/{h}"))]
    if shutil.which(cxx) is None:
        missing.append("g++")
    return missing


def _target(cxx: str) -> Path:
    """The cache directory of the build of the current sources with ``cxx``."""
    digest = hashlib.sha256(f"{VARIANT}\0{cxx}\0".encode())
    for name in SOURCES:
        digest.update(name.encode() + b"\0" + (PEER_SRC / name).read_bytes())
    return CACHE / "cgal_peer" / digest.hexdigest()[:16]


def cached() -> Path | None:
    """The directory of an earlier build of the current sources, or None (never builds)."""
    target = _target(os.environ.get("CXX", "g++"))
    return target if all((target / b).exists() for b in BINARIES) else None


def build(timeout: float = 600) -> tuple[Path | None, str]:
    """(directory with the peer binaries, note). The directory is None if unavailable."""
    cxx = os.environ.get("CXX", "g++")
    missing = _missing_packages(cxx)
    if missing:
        return None, ("CGAL peer skipped: missing Debian packages " + " ".join(missing)
                      + " (apt-get install -y " + " ".join(missing) + ")")
    target = _target(cxx)
    if all((target / b).exists() for b in BINARIES):
        return target, f"CGAL peer: cached build in {target}"
    # Build in a fresh directory and rename it into place, so that an interrupted or
    # concurrent build never leaves a half-written binary under ``target``.
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix="build-", dir=target.parent))
    try:
        for name in SOURCES:  # keep the sources next to the binary they produced
            shutil.copy2(PEER_SRC / name, tmp / name)
        try:
            proc = subprocess.run(["bash", str(PEER_SRC / "build.sh"), str(tmp), VARIANT],
                                  cwd=tmp, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return None, f"CGAL peer build timed out after {timeout:.0f} s"
        if proc.returncode != 0 or not all((tmp / b).exists() for b in BINARIES):
            tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
            return None, "CGAL peer build failed: " + " | ".join(tail)
        if target.exists() and not (target / BINARY).exists():
            shutil.rmtree(target, ignore_errors=True)  # a stale directory without binary
        try:
            tmp.rename(target)
        except OSError:  # another process finished the same build first
            if not (target / BINARY).exists():
                raise
            return target, f"CGAL peer: cached build in {target}"
        return target, f"CGAL peer: built {BINARY} from {PEER_SRC} in {target}"
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _one(binary: Path, poly: Path, mode: str, timeout: float) -> float:
    proc = subprocess.run([str(binary), str(poly), mode, "--quiet"], capture_output=True,
                          text=True, timeout=timeout)
    if proc.returncode != 0:
        raise RuntimeError(f"exit {proc.returncode}: {proc.stderr.strip()[-200:]}")
    for line in proc.stdout.splitlines():
        if line.startswith("TIME compute"):
            return float(line.split()[2])
    raise RuntimeError("no 'TIME compute' line in the peer's output")


def run(bindir: Path, poly: Path, repeat: int, timeout: float) -> dict:
    """Median / min of the peer's compute time per mode, one fresh process per run."""
    out: dict = {"binary": BINARY, "input": str(poly)}
    for mode in MODES:
        try:
            ts = [_one(bindir / BINARY, poly, mode, timeout) for _ in range(repeat)]
            out[mode] = {"median_s": statistics.median(ts), "min_s": min(ts), "runs": len(ts)}
        except subprocess.TimeoutExpired:
            out[mode] = {"error": f"timeout ({timeout:.0f} s)"}
        except RuntimeError as exc:
            out[mode] = {"error": str(exc)}
    return out
