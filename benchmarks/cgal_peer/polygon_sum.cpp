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
//            (decimal integers or fractions p/q); blank lines and '#' lines are ignored.
//            Outer boundaries may run either way (they are made counter-clockwise), holes
//            likewise (made clockwise).
//
// Output:
//     area <p/q>                 the exact area of the sum (outer minus holes)
//     area_double <x>
//     holes <H>  outer_vertices <V>
//     TIME compute <seconds> s   minkowski_sum_2 and the area (parsing excluded)
// Exit status 0 on success, 2 on bad usage or input.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Exact = Kernel::FT::ET;  // the lazy kernel's exact rational type
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

namespace {

struct Input {
  Polygon outer[2];
  std::vector<Polygon> holes[2];
};

int fail(const std::string& message) {
  std::cerr << "polygon_sum: " << message << "\n";
  return 2;
}

bool read_input(const char* path, Input& input, std::string& error) {
  std::ifstream file(path);
  if (!file) {
    error = std::string("cannot open ") + path;
    return false;
  }
  Polygon* current = nullptr;
  std::string line;
  int number = 0;
  while (std::getline(file, line)) {
    ++number;
    std::istringstream words(line);
    std::string first;
    if (!(words >> first) || first[0] == '#') continue;
    if (first == "A" || first == "B") {
      int k = first == "A" ? 0 : 1;
      std::string second;
      if (words >> second) {
        if (second != "hole") {
          error = "line " + std::to_string(number) + ": expected 'hole' after " + first;
          return false;
        }
        input.holes[k].emplace_back();
        current = &input.holes[k].back();
      } else {
        current = &input.outer[k];
      }
      continue;
    }
    std::string second;
    if (current == nullptr || !(words >> second)) {
      error = "line " + std::to_string(number) + ": expected a block name or 'x y'";
      return false;
    }
    try {
      current->push_back(Point(Kernel::FT(Exact(first)), Kernel::FT(Exact(second))));
    } catch (...) {
      error = "line " + std::to_string(number) + ": not a rational coordinate";
      return false;
    }
  }
  for (int k = 0; k < 2; ++k) {
    if (input.outer[k].size() < 3) {
      error = std::string("polygon ") + (k == 0 ? "A" : "B") + " needs 3 vertices or more";
      return false;
    }
  }
  return true;
}

PolygonWithHoles oriented(Polygon outer, std::vector<Polygon> holes, bool& simple) {
  simple = outer.is_simple();
  if (outer.is_clockwise_oriented()) outer.reverse_orientation();
  for (Polygon& hole : holes) {
    simple = simple && hole.is_simple();
    if (hole.is_counterclockwise_oriented()) hole.reverse_orientation();
  }
  return PolygonWithHoles(outer, holes.begin(), holes.end());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return fail("usage: polygon_sum FILE");
  Input input;
  std::string error;
  if (!read_input(argv[1], input, error)) return fail(error);
  bool simple_a = true, simple_b = true;
  PolygonWithHoles a = oriented(input.outer[0], input.holes[0], simple_a);
  PolygonWithHoles b = oriented(input.outer[1], input.holes[1], simple_b);
  if (!simple_a || !simple_b) return fail("a boundary is not simple");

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
