#include "core/cgal/delaunay.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>

#include "core/util/error.h"

namespace hexable {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
}  // namespace

std::vector<std::array<int, 4>> delaunay_tetrahedra(const std::vector<std::array<double, 3>>& points) {
  std::vector<std::pair<Kernel::Point_3, int>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(Kernel::Point_3(points[i][0], points[i][1], points[i][2]), static_cast<int>(i));
  const Delaunay dt(input.begin(), input.end());
  if (dt.dimension() < 3) throw Error("delaunay_tetrahedra: the points span no volume");
  std::vector<std::array<int, 4>> tets;
  tets.reserve(dt.number_of_finite_cells());
  // CGAL orients every finite cell positively.
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    tets.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
  std::sort(tets.begin(), tets.end());  // an order independent of CGAL's internal storage
  return tets;
}

}  // namespace hexable
