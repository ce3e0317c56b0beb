// polygon_sum: the CGAL peer of the benchmark runner's polygon group.
//
// Computes the exact Minkowski sum of two polygons (with holes) by CGAL 5.5's
// minkowski_sum_2 (reduced convolution, exact rational kernel), and prints its exact
// area, its number of outer boundaries and holes, and the time of the sum. The runner
// (benchmarks/peers.py) writes each polygon case in the input format below and compares
// the area, the holes and the time with minkowski_exact's filled sum of the same pair.
//
// Command line:
//     polygon_sum FILE
//
//   FILE     blocks "A" / "B" (the outer boundary of the first / second polygon) and
//            "A hole" / "B hole" (a hole of it), each followed by lines "x y" of one vertex
//            (decimal integers or fractions p/q); see polygon_input.h.
//
// Output:
//     area <p/q>                 the exact area of the sum (outer minus holes)
//     area_double <x>
//     holes <H>  outer_vertices <V>
//     TIME compute <seconds> s   minkowski_sum_2 and the area (parsing excluded)
// Exit status 0 on success, 2 on bad usage or input.

#include <CGAL/minkowski_sum_2.h>

#include <chrono>
#include <iostream>

#include "polygon_input.h"

using namespace polygon_input;

int main(int argc, char** argv) {
  if (argc != 2) return fail("polygon_sum", "usage: polygon_sum FILE");
  Input input;
  std::string error;
  if (!read_input(argv[1], 2, {}, input, error)) return fail("polygon_sum", error);
  bool simple_a = true, simple_b = true;
  PolygonWithHoles a = oriented(input.outer[0], input.holes[0], simple_a);
  PolygonWithHoles b = oriented(input.outer[1], input.holes[1], simple_b);
  if (!simple_a || !simple_b) return fail("polygon_sum", "a boundary is not simple");

  auto start = std::chrono::steady_clock::now();
  PolygonWithHoles sum = minkowski_sum_2(a, b);
  Kernel::FT area = sum.outer_boundary().area();
  for (auto hole = sum.holes_begin(); hole != sum.holes_end(); ++hole) area += hole->area();
  Exact exact = CGAL::exact(area);  // forces the lazy kernel's exact value
  auto stop = std::chrono::steady_clock::now();

  std::cout << "method: CGAL::minkowski_sum_2 (reduced convolution, Epeck)\n";
  std::cout << "area " << exact << "\n";
  std::cout << "area_double " << CGAL::to_double(exact) << "\n";
  std::cout << "holes " << sum.number_of_holes() << "  outer_vertices "
            << sum.outer_boundary().size() << "\n";
  std::cout << "TIME compute " << std::chrono::duration<double>(stop - start).count()
            << " s\n";
  return 0;
}
