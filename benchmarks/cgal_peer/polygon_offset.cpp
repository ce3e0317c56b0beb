// polygon_offset: the CGAL peer of the benchmark runner's shapes group.
//
// Offsets a polygon (with holes) by a radius r with CGAL 5.5's approximated_offset_2
// (convolution method; Gps_circle_segment_traits_2 over the exact kernel Epeck: the
// result's edges are line segments and circular arcs whose end points are rational
// approximations within eps), and insets the outer boundary by the same r with
// approximated_inset_2 (the tube around the boundary = offset minus inset). Prints the
// area of each region (in doubles: segments by the shoelace formula, arcs add their
// circular segments) and the time of each. The runner (benchmarks/shapes.py) compares the
// offset's area and time with minkowski_exact's filled sum polygon ⊕ disc of radius r.
//
// Command line:
//     polygon_offset FILE [EPS]      EPS defaults to 1e-6
//
//   FILE     block "A" (and "A hole" blocks) in the format of polygon_input.h, and a line
//            "radius r" (a decimal or a fraction p/q).
//
// Output:
//     area_double <x>              the area of the offset region (outer minus holes)
//     holes <H>  curves <C>        holes and x-monotone curves of the outer boundary
//     TIME compute <seconds> s     approximated_offset_2 and the area (parsing excluded)
//     inset_area_double <x>  inset_polygons <K>
//     TIME inset <seconds> s       approximated_inset_2 and its area
// Exit status 0 on success, 2 on bad usage or input.

#include <CGAL/Gps_circle_segment_traits_2.h>
#include <CGAL/approximated_offset_2.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <list>

#include "polygon_input.h"

using namespace polygon_input;
using Traits = CGAL::Gps_circle_segment_traits_2<Kernel>;
using OffsetPolygon = Traits::Polygon_2;
using OffsetPolygonWithHoles = Traits::Polygon_with_holes_2;

namespace {

// Twice the signed area enclosed by a boundary of segments and circular arcs: the
// integral of x dy - y dx along it. An arc from p to q on the circle of centre c and
// radius R, turning by the angle θ (positive counter-clockwise), gives
// cx (qy - py) - cy (qx - px) + R² θ; an x-monotone arc turns by at most π.
double twice_area(const OffsetPolygon& boundary) {
  double sum = 0;
  for (auto cv = boundary.curves_begin(); cv != boundary.curves_end(); ++cv) {
    double px = CGAL::to_double(cv->source().x()), py = CGAL::to_double(cv->source().y());
    double qx = CGAL::to_double(cv->target().x()), qy = CGAL::to_double(cv->target().y());
    if (!cv->is_circular()) {
      sum += px * qy - py * qx;
      continue;
    }
    Kernel::Circle_2 circle = cv->supporting_circle();
    double cx = CGAL::to_double(circle.center().x()), cy = CGAL::to_double(circle.center().y());
    double r2 = CGAL::to_double(circle.squared_radius());
    double ux = px - cx, uy = py - cy, vx = qx - cx, vy = qy - cy;
    double theta = std::fabs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
    if (theta < 1e-300 && (ux != vx || uy != vy)) theta = 0;
    if (cv->orientation() == CGAL::CLOCKWISE) theta = -theta;
    sum += cx * (qy - py) - cy * (qx - px) + r2 * theta;
  }
  return sum;
}

double area(const OffsetPolygonWithHoles& region) {
  double twice = twice_area(region.outer_boundary());
  for (auto hole = region.holes_begin(); hole != region.holes_end(); ++hole)
    twice += twice_area(*hole);  // holes run clockwise: negative
  return twice / 2;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const char* program = "polygon_offset";
  if (argc != 2 && argc != 3) return fail(program, "usage: polygon_offset FILE [EPS]");
  double eps = argc == 3 ? std::atof(argv[2]) : 1e-6;
  if (!(eps > 0)) return fail(program, "EPS must be positive");
  PolygonWithHoles polygon;
  Kernel::FT radius;
  std::string error;
  if (!read_offset_input(argv[1], polygon, radius, error)) return fail(program, error);

  auto start = std::chrono::steady_clock::now();
  OffsetPolygonWithHoles offset = polygon.number_of_holes() == 0
      ? CGAL::approximated_offset_2(polygon.outer_boundary(), radius, eps)
      : CGAL::approximated_offset_2(polygon, radius, eps);
  double offset_area = area(offset);
  double offset_s = seconds_since(start);

  start = std::chrono::steady_clock::now();
  std::list<OffsetPolygon> inset;
  CGAL::approximated_inset_2(polygon.outer_boundary(), radius, eps, std::back_inserter(inset));
  double inset_area = 0;
  for (const OffsetPolygon& piece : inset)  // (CGAL returns them clockwise)
    inset_area += std::fabs(twice_area(piece)) / 2;
  double inset_s = seconds_since(start);

  print_offset_report("CGAL::approximated_offset_2 (Gps_circle_segment_traits_2, Epeck), eps " +
                          std::to_string(eps),
                      offset_area, offset.number_of_holes(), offset.outer_boundary().size(),
                      offset_s, inset_area, inset.size(), inset_s);
  return 0;
}
