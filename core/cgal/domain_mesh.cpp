#include "core/cgal/domain_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/mesh/tet_mesh.h"  // kTetFace: the outward faces of a positive tet
#include "core/util/error.h"
#include "core/util/vec3.h"

namespace hexable {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

// Implicit functions: negative inside.
K::FT ball_function(const Point& p) { return p.x() * p.x() + p.y() * p.y() + p.z() * p.z() - 1; }
K::FT torus_function(const Point& p) {
  const double ring = std::sqrt(p.x() * p.x() + p.y() * p.y()) - 1.0;
  return ring * ring + p.z() * p.z() - 0.4 * 0.4;
}

// The even permutation of t that puts its smallest id first (orientation is kept).
std::array<int, 4> canonical_rotation(std::array<int, 4> t) {
  const int m = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
  static constexpr int kEven[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
  std::array<int, 4> r;
  for (int i = 0; i < 4; ++i) r[i] = t[kEven[m][i]];
  // Of the three cyclic (even) rotations of the last three, take the smallest.
  std::array<int, 4> best = r;
  for (int k = 0; k < 2; ++k) {
    r = {r[0], r[2], r[3], r[1]};
    best = std::min(best, r);
  }
  return best;
}

std::array<int, 3> sorted(std::array<int, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

SimpleDomain parse_simple_domain(const std::string& name) {
  if (name == "ball") return SimpleDomain::ball;
  if (name == "torus") return SimpleDomain::torus;
  throw Error("unknown domain '" + name + "' (known: ball, torus)");
}

const char* domain_name(SimpleDomain d) { return d == SimpleDomain::ball ? "ball" : "torus"; }

double estimated_tet_count(SimpleDomain domain, double cell_size) {
  const double volume = domain == SimpleDomain::ball ? 4 * M_PI / 3 : 2 * M_PI * M_PI * 1.0 * 0.4 * 0.4;
  return 4.5 * volume / (cell_size * cell_size * cell_size);
}

TetSoup mesh_simple_domain(SimpleDomain domain, const DomainMeshOptions& options) {
  const double h = options.cell_size;
  if (!std::isfinite(h) || h <= 0 || h > 10)
    throw Error("cell size must be a number in (0, 10], got " + std::to_string(h));
  if (const double n = estimated_tet_count(domain, h); !(n <= options.max_tets)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "cell size %g gives about %.2g tetrahedra for the %s, above the limit %.3g "
                  "(raise it with --max-tets)", h, n, domain_name(domain), options.max_tets);
    throw Error(buf);
  }
  // Mesh_3 draws its random choices from CGAL's default generator: seeding it makes the mesh
  // reproducible (the refinement itself runs sequentially).
  CGAL::get_default_random() = CGAL::Random(static_cast<unsigned int>(options.seed));
  const bool ball = domain == SimpleDomain::ball;
  Domain cgal_domain = Domain::create_implicit_mesh_domain(
      ball ? ball_function : torus_function, K::Sphere_3(CGAL::ORIGIN, ball ? 4.0 : 2.25),
      CGAL::parameters::relative_error_bound = 1e-8);
  namespace p = CGAL::parameters;  // CGAL 5.5 named parameters (Boost.Parameter keywords)
  Criteria criteria(p::facet_angle = 25, p::facet_size = h, p::facet_distance = h / 8,
                    p::cell_radius_edge_ratio = 2.5, p::cell_size = h);
  // No perturbation and no sliver exudation: exudation orders its work by handle addresses,
  // so its result changed from run to run for one seed (measured); without it the same seed
  // gives the same mesh in every process.
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(cgal_domain, criteria, CGAL::parameters::no_perturb(),
                                            CGAL::parameters::no_exude());

  // Canonical numbering, independent of CGAL's handle addresses (which vary between runs):
  // vertices by lexicographic coordinates, each tet rotated by an even permutation to start at
  // its smallest id, tets sorted.
  TetSoup out;
  std::map<std::array<double, 3>, int> index;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    for (int i = 0; i < 4; ++i) {
      const auto& p = c->vertex(i)->point();
      index.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, 0);
    }
  for (auto& [p, i] : index) {
    i = static_cast<int>(out.points.size());
    out.points.push_back(p);
  }
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<int, 4> t;
    for (int i = 0; i < 4; ++i) {
      const auto& p = c->vertex(i)->point();
      t[i] = index.at({p.x(), p.y(), p.z()});
    }
    if (orient3d(out.points[t[0]], out.points[t[1]], out.points[t[2]], out.points[t[3]]) < 0)
      std::swap(t[2], t[3]);
    out.tets.push_back(canonical_rotation(t));
  }
  std::sort(out.tets.begin(), out.tets.end());
  // Boundary = faces of exactly one tet, kept with that tet's outward orientation.
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces;
  for (const auto& t : out.tets)
    for (const auto& f : kTetFace) {
      const std::array<int, 3> tri{t[f[0]], t[f[1]], t[f[2]]};
      auto& entry = faces[sorted(tri)];
      entry.first++;
      entry.second = tri;
    }
  for (const auto& [k, entry] : faces)
    if (entry.first == 1) out.boundary_triangles.push_back(entry.second);
  return out;
}

std::string validate_tet_soup(const TetSoup& mesh) {
  const int n = static_cast<int>(mesh.points.size());
  std::map<std::array<int, 3>, int> face_count;
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) {
    const auto& t = mesh.tets[i];
    for (int v : t)
      if (v < 0 || v >= n) return "t" + std::to_string(i) + ": vertex id out of range";
    if (!(orient3d(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]) > 0))
      return "t" + std::to_string(i) + ": not positively oriented";
    for (const auto& f : kTetFace) face_count[sorted({t[f[0]], t[f[1]], t[f[2]]})]++;
  }
  std::size_t boundary = 0;
  for (const auto& [f, count] : face_count) {
    if (count > 2) return "a face is shared by more than two tets";
    boundary += count == 1;
  }
  if (boundary != mesh.boundary_triangles.size()) return "boundary triangle count mismatch";
  for (const auto& b : mesh.boundary_triangles) {
    auto it = face_count.find(sorted(b));
    if (it == face_count.end() || it->second != 1) return "a boundary triangle is not a boundary face";
  }
  return "";
}

}  // namespace hexable
