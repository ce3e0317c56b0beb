// polygon_exact_offset: the exact CGAL peer of the shapes group's filled n-gon ⊕ disk.
//
// Offsets a simple polygon by a rational radius r with CGAL 5.5's exact
// offset_polygon_2, and insets it with inset_polygon_2 (Arr_conic_traits_2 over CORE:
// rational kernel for the input, algebraic kernel for the output, as in CGAL's example
// Minkowski_sum_2/exact_offset.cpp). The result's boundary is segments and circular arcs
// with algebraic end points, exactly. The area is computed in doubles from each
// x-monotone arc's polyline approximation (64 points per arc: a drawing matter, the
// offset itself is exact); the runner (benchmarks/shapes.py) compares it with
// minkowski_exact's filled sum polygon ⊕ disk of radius r.
//
// Command line:
//     polygon_exact_offset FILE
//
//   FILE     block "A" in the format of polygon_input.h (no holes), and a line
//            "radius r" (a decimal or a fraction p/q).
//
// Output:
//     area_double <x>              the area of the offset region (outer minus holes)
//     holes <H>  curves <C>        holes and x-monotone curves of the outer boundary
//     TIME compute <seconds> s     offset_polygon_2 (parsing and the area excluded)
//     inset_area_double <x>  inset_polygons <K>
//     TIME inset <seconds> s       inset_polygon_2
// Exit status 0 on success, 2 on bad usage or input.

#define CGAL_USE_CORE 1
#include <CGAL/Arr_conic_traits_2.h>
#include <CGAL/CORE_algebraic_number_traits.h>
#include <CGAL/Cartesian.h>
#include <CGAL/Gps_traits_2.h>
#include <CGAL/offset_polygon_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <list>
#include <sstream>
#include <vector>

#include "polygon_input.h"

using namespace polygon_input;
using NtTraits = CGAL::CORE_algebraic_number_traits;
using Rational = NtTraits::Rational;
using Algebraic = NtTraits::Algebraic;
using RatKernel = CGAL::Cartesian<Rational>;
using AlgKernel = CGAL::Cartesian<Algebraic>;
using ConicTraits = CGAL::Arr_conic_traits_2<RatKernel, AlgKernel, NtTraits>;
using RatPolygon = CGAL::Polygon_2<RatKernel>;
using GpsTraits = CGAL::Gps_traits_2<ConicTraits>;
using OffsetPolygon = GpsTraits::Polygon_2;
using OffsetPolygonWithHoles = GpsTraits::Polygon_with_holes_2;

namespace {

Rational to_rational(const Kernel::FT& value) {
  std::ostringstream text;
  text << CGAL::exact(value);  // p/q of the lazy kernel's exact number
  return Rational(text.str());
}

// Twice the signed area of a boundary of x-monotone conic arcs, by the shoelace formula
// over each arc's polyline approximation (its end points included; CGAL gives it from
// left to right, turned to run along the boundary).
double twice_area(const OffsetPolygon& boundary) {
  double sum = 0;
  for (auto cv = boundary.curves_begin(); cv != boundary.curves_end(); ++cv) {
    std::vector<std::pair<double, double>> points;
    cv->polyline_approximation(64, std::back_inserter(points));
    if (cv->source() != cv->left()) std::reverse(points.begin(), points.end());
    for (std::size_t k = 0; k + 1 < points.size(); ++k)
      sum += points[k].first * points[k + 1].second - points[k].second * points[k + 1].first;
  }
  return sum;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const char* program = "polygon_exact_offset";
  if (argc != 2) return fail(program, "usage: polygon_exact_offset FILE");
  PolygonWithHoles polygon;
  Kernel::FT given_radius;
  std::string error;
  if (!read_offset_input(argv[1], polygon, given_radius, error)) return fail(program, error);
  if (polygon.number_of_holes() != 0) return fail(program, "holes are not supported here");
  RatPolygon outer;
  for (const Point& p : polygon.outer_boundary().container())
    outer.push_back(RatKernel::Point_2(to_rational(p.x()), to_rational(p.y())));
  Rational radius = to_rational(given_radius);
  ConicTraits traits;

  auto start = std::chrono::steady_clock::now();
  OffsetPolygonWithHoles offset = CGAL::offset_polygon_2(outer, radius, traits);
  double offset_s = seconds_since(start);
  double twice = twice_area(offset.outer_boundary());
  for (auto hole = offset.holes_begin(); hole != offset.holes_end(); ++hole)
    twice += twice_area(*hole);

  start = std::chrono::steady_clock::now();
  std::list<OffsetPolygon> inset;
  CGAL::inset_polygon_2(outer, radius, traits, std::back_inserter(inset));
  double inset_s = seconds_since(start);
  double inset_area = 0;
  for (const OffsetPolygon& piece : inset) inset_area += std::fabs(twice_area(piece)) / 2;

  print_offset_report("CGAL::offset_polygon_2 (Arr_conic_traits_2 over CORE), exact",
                      twice / 2, offset.number_of_holes(), offset.outer_boundary().size(),
                      offset_s, inset_area, inset.size(), inset_s);
  return 0;
}
