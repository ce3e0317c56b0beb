#!/usr/bin/env bash
# Builds the CGAL peers of the benchmark runner (this directory): curve_topology.cpp in
# each variant below, polygon_sum.cpp (CGAL's minkowski_sum_2, the polygon group's
# peer) -> OUTDIR/polygon_sum, polygon_offset.cpp (CGAL's approximated_offset_2, the
# shapes group's peer) -> OUTDIR/polygon_offset, and polygon_exact_offset.cpp (its exact
# offset_polygon_2 over CORE) -> OUTDIR/polygon_exact_offset; all include polygon_input.h.
#
#   build.sh [OUTDIR] [VARIANT ...]     OUTDIR defaults to the current directory
#
# Variants (default: core):
#   core  -> OUTDIR/curve_topology_core   Integer = CORE::BigInt (CGAL's bundled CORE);
#                                         the binary benchmarks/peers.py times
#   gmp   -> OUTDIR/curve_topology_gmp    Integer = CGAL::Gmpz, intervals via MPFI
#
# CGAL 5.5 is header-only here (no libCGAL to link). Debian packages: g++ libcgal-dev
# libgmp-dev libmpfr-dev libmpfi-dev libboost-dev. About half a minute to two minutes per
# variant. The compiler is $CXX (default g++).
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
SRC="$HERE/curve_topology.cpp"
OUT="${1:-.}"
shift || true
VARIANTS=("$@")
[ ${#VARIANTS[@]} -eq 0 ] && VARIANTS=(core)
CXX="${CXX:-g++}"
# -frounding-math: CGAL's interval arithmetic changes the rounding mode.
FLAGS=(-O2 -DNDEBUG -std=c++17 -frounding-math)
mkdir -p "$OUT"
for v in "${VARIANTS[@]}"; do
  case "$v" in
    core) extra=(-DCGAL_USE_CORE=1); libs=(-lmpfr -lgmp) ;;
    gmp)  extra=(-DPEER_GMP_INTEGER -DCGAL_USE_MPFI); libs=(-lmpfi -lmpfr -lgmp) ;;
    *) echo "build.sh: unknown variant '$v' (core or gmp)" >&2; exit 2 ;;
  esac
  echo "+ $CXX ${FLAGS[*]} ${extra[*]} curve_topology.cpp -o $OUT/curve_topology_$v ${libs[*]}"
  "$CXX" "${FLAGS[@]}" "${extra[@]}" "$SRC" -o "$OUT/curve_topology_$v" "${libs[@]}"
done
echo "+ $CXX ${FLAGS[*]} polygon_sum.cpp -o $OUT/polygon_sum -lmpfr -lgmp"
"$CXX" "${FLAGS[@]}" "$HERE/polygon_sum.cpp" -o "$OUT/polygon_sum" -lmpfr -lgmp
echo "+ $CXX ${FLAGS[*]} polygon_offset.cpp -o $OUT/polygon_offset -lmpfr -lgmp"
"$CXX" "${FLAGS[@]}" "$HERE/polygon_offset.cpp" -o "$OUT/polygon_offset" -lmpfr -lgmp
echo "+ $CXX ${FLAGS[*]} polygon_exact_offset.cpp -o $OUT/polygon_exact_offset -lmpfr -lgmp"
"$CXX" "${FLAGS[@]}" "$HERE/polygon_exact_offset.cpp" -o "$OUT/polygon_exact_offset" -lmpfr -lgmp
