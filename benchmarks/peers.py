"""Peer 1: CGAL 5.5's certified topology of one implicit curve (``/work/shared/peers``).

The peer's sources are never copied into the repository: :func:`build` copies
``build.sh`` + ``main.cpp`` from the shared peer directory into a cache directory outside
the repository (``~/.cache/minkowski_exact/peers/cgal_curve_topology/<hash>``), runs
``build.sh`` there once, and reuses the binaries while the sources are unchanged. If the
Debian headers (libcgal-dev, libgmp-dev, libmpfr-dev, libmpfi-dev, libboost-dev) or g++
are missing it returns a note instead; this module never installs anything.

Input format of the peer: a ``#`` comment line, then lines ``i j c`` for c·x^i·y^j.
Its report contains ``TIME compute <seconds> s`` (curve construction -> certified topology,
parsing excluded), which is what we time; one fresh process per run, as ``run.sh`` does.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import statistics
import subprocess
from pathlib import Path

PEER_DIR = Path(os.environ.get("MINKOWSKI_CGAL_PEER", "/work/shared/peers/cgal_curve_topology"))
CACHE = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "minkowski_exact" / "peers"
HEADERS = {
    "libcgal-dev": "/usr/include/CGAL/version.h",
    "libgmp-dev": "/usr/include/gmp.h",
    "libmpfr-dev": "/usr/include/mpfr.h",
    "libmpfi-dev": "/usr/include/mpfi.h",
    "libboost-dev": "/usr/include/boost/version.hpp",
}
BINARY = "curve_topology_core"  # CORE integers: the peer README's reference figures
MODES = ("ca", "arr")


def write_poly(F, path: Path, comment: str) -> None:
    """Write F(x, y) (fmpz_mpoly in x, y, u, v; only x, y occur) in the peer's format."""
    lines = [f"# {comment}"]
    for exps, c in sorted(F.to_dict().items()):
        if any(exps[2:]):
            raise ValueError("the implicit equation must not involve u, v")
        lines.append(f"{exps[0]} {exps[1]} {int(c)}")
    path.write_text("\n".join(lines) + "\n")


def build(timeout: float = 300) -> tuple[Path | None, str]:
    """(directory with the peer binary, note). The directory is None if unavailable."""
    if not (PEER_DIR / "main.cpp").exists():
        return None, f"CGAL peer sources not found in {PEER_DIR}"
    missing = [pkg for pkg, h in HEADERS.items()
               if not Path(h).exists() and not any(Path("/usr/include").glob("*/" + Path(h).name))]
    if shutil.which(os.environ.get("CXX", "g++")) is None:
        missing.append("g++")
    if missing:
        return None, ("CGAL peer skipped: missing Debian packages " + " ".join(missing)
                      + " (apt-get install -y " + " ".join(missing) + ")")
    digest = hashlib.sha256()
    for name in ("build.sh", "main.cpp"):
        digest.update((PEER_DIR / name).read_bytes())
    target = CACHE / "cgal_curve_topology" / digest.hexdigest()[:16]
    if (target / BINARY).exists():
        return target, f"CGAL peer: cached build in {target}"
    target.mkdir(parents=True, exist_ok=True)
    for name in ("build.sh", "main.cpp"):
        shutil.copy2(PEER_DIR / name, target / name)
    try:
        proc = subprocess.run(["bash", str(target / "build.sh")], cwd=target, capture_output=True,
                              text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, f"CGAL peer build timed out after {timeout:.0f} s"
    if proc.returncode != 0 or not (target / BINARY).exists():
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
        return None, "CGAL peer build failed: " + " | ".join(tail)
    return target, f"CGAL peer: built in {target}"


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
