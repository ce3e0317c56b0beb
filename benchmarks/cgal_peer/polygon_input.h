// polygon_input.h: the input format of the polygon peers (polygon_sum.cpp,
// polygon_offset.cpp) of the benchmark runner.
//
//   blocks "A" / "B" (the outer boundary of the first / second polygon) and "A hole" /
//   "B hole" (a hole of it), each followed by lines "x y" of one vertex (decimal integers
//   or fractions p/q); lines "NAME value" for a parameter NAME the program asks for
//   (polygon_offset: "radius r"); blank lines and '#' lines are ignored. Outer boundaries
//   may run either way (oriented() makes them counter-clockwise), holes likewise (made
//   clockwise).
#ifndef MINKOWSKI_EXACT_POLYGON_INPUT_H
#define MINKOWSKI_EXACT_POLYGON_INPUT_H

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace polygon_input {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Exact = Kernel::FT::ET;  // the lazy kernel's exact rational type
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

struct Input {
  Polygon outer[2];
  std::vector<Polygon> holes[2];
  std::map<std::string, Exact> parameters;  // "NAME value" lines
};

inline int fail(const char* program, const std::string& message) {
  std::cerr << program << ": " << message << "\n";
  return 2;
}

// Reads FILE into `input`: the polygons "A" (and "B" when `operands` is 2) and the
// parameters named in `names`, each of which must be given.
inline bool read_input(const char* path, int operands, const std::set<std::string>& names,
                       Input& input, std::string& error) {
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
    std::string first, second;
    if (!(words >> first) || first[0] == '#') continue;
    const std::string where = "line " + std::to_string(number) + ": ";
    if (first == "A" || (first == "B" && operands == 2)) {
      int k = first == "A" ? 0 : 1;
      if (words >> second) {
        if (second != "hole") {
          error = where + "expected 'hole' after " + first;
          return false;
        }
        input.holes[k].emplace_back();
        current = &input.holes[k].back();
      } else {
        current = &input.outer[k];
      }
      continue;
    }
    bool parameter = names.count(first) > 0;
    if ((current == nullptr && !parameter) || !(words >> second)) {
      error = where + "expected a block name, a parameter or 'x y'";
      return false;
    }
    try {
      if (parameter)
        input.parameters[first] = Exact(second);
      else
        current->push_back(Point(Kernel::FT(Exact(first)), Kernel::FT(Exact(second))));
    } catch (...) {
      error = where + "not a rational number";
      return false;
    }
  }
  for (int k = 0; k < operands; ++k) {
    if (input.outer[k].size() < 3) {
      error = std::string("polygon ") + (k == 0 ? "A" : "B") + " needs 3 vertices or more";
      return false;
    }
  }
  for (const std::string& name : names) {
    if (!input.parameters.count(name)) {
      error = "the parameter '" + name + "' is missing";
      return false;
    }
  }
  return true;
}

// The polygon with holes, outer boundary counter-clockwise and holes clockwise;
// `simple` tells whether every boundary is simple.
inline PolygonWithHoles oriented(Polygon outer, std::vector<Polygon> holes, bool& simple) {
  simple = outer.is_simple();
  if (outer.is_clockwise_oriented()) outer.reverse_orientation();
  for (Polygon& hole : holes) {
    simple = simple && hole.is_simple();
    if (hole.is_counterclockwise_oriented()) hole.reverse_orientation();
  }
  return PolygonWithHoles(outer, holes.begin(), holes.end());
}

// The offset peers' input: block "A" (and its holes) and a line "radius r"; false with
// `error` set when it is unreadable, a boundary is not simple or r is not positive.
inline bool read_offset_input(const char* path, PolygonWithHoles& polygon, Kernel::FT& radius,
                              std::string& error) {
  Input input;
  if (!read_input(path, 1, {"radius"}, input, error)) return false;
  bool simple = true;
  polygon = oriented(input.outer[0], input.holes[0], simple);
  if (!simple) {
    error = "a boundary is not simple";
    return false;
  }
  radius = Kernel::FT(input.parameters["radius"]);
  if (!(radius > 0)) {
    error = "the radius must be positive";
    return false;
  }
  return true;
}

// The offset peers' report (see polygon_offset.cpp and polygon_exact_offset.cpp).
inline void print_offset_report(const std::string& method, double area, std::size_t holes,
                                std::size_t curves, double offset_s, double inset_area,
                                std::size_t inset_polygons, double inset_s) {
  std::cout << "method: " << method << "\n";
  std::cout.precision(17);
  std::cout << "area_double " << area << "\n";
  std::cout << "holes " << holes << "  curves " << curves << "\n";
  std::cout << "TIME compute " << offset_s << " s\n";
  std::cout << "inset_area_double " << inset_area << "  inset_polygons " << inset_polygons
            << "\n";
  std::cout << "TIME inset " << inset_s << " s\n";
}

}  // namespace polygon_input

#endif  // MINKOWSKI_EXACT_POLYGON_INPUT_H
