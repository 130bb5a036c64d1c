#include "core/param/seamless/map_validity.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <span>

#include "core/mesh/feature_tags.h"
#include "core/util/rotation_eigen.h"
#include "core/util/wedge_angle.h"

namespace hexable {

namespace {

Eigen::Matrix3d edge_matrix(const std::array<Eigen::Vector3d, 4>& c) {
  Eigen::Matrix3d e;
  for (int k = 0; k < 3; ++k) e.col(k) = c[k + 1] - c[0];
  return e;
}

int slot_of(const TetMesh& m, int t, int v) {
  return static_cast<int>(std::find(m.tets[t].begin(), m.tets[t].end(), v) - m.tets[t].begin());
}

void check_injective(const TetMesh& m, const ParamMap& p, const MapValidityOptions& o, MapValidity& r) {
  r.min_det = std::numeric_limits<double>::infinity();
  for (int t = 0; t < m.num_tets(); ++t) {
    std::array<Eigen::Vector3d, 4> x;
    for (int k = 0; k < 4; ++k) x[k] = to_eigen(m.points[m.tets[t][k]]);
    const double det = edge_matrix(p.u[t]).determinant() / edge_matrix(x).determinant();
    r.min_det = std::min(r.min_det, det);
    if (det > o.min_det) continue;
    if (r.flipped++ < 20) r.flipped_tets.push_back(t);
  }
  r.injective = r.flipped == 0;
}

// The largest deviation of the image of the vertex set `vs` (of tetrahedron t) from a plane
// u_k = const (dim 2) or a line along an axis (dim 1), over the best axis k.
double misalignment(const TetMesh& m, const ParamMap& p, int t, std::span<const int> vs, int dim) {
  std::array<Eigen::Vector3d, 3> u;
  for (std::size_t k = 0; k < vs.size(); ++k) u[k] = p.u[t][slot_of(m, t, vs[k])];
  double best = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    double worst = 0;
    for (std::size_t k = 1; k < vs.size(); ++k)
      for (int a = 0; a < 3; ++a)
        if ((dim == 2) == (a == axis)) worst = std::max(worst, std::abs(u[k][a] - u[0][a]));
    best = std::min(best, worst);
  }
  return best;
}

void check_aligned(const TetMesh& m, const ParamMap& p, MapValidity& r) {
  auto note = [&](double d) {
    r.max_misalignment = std::max(r.max_misalignment, d);
    r.misaligned += d > r.tolerance;
  };
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o >= 0 && (!on_feature_surface(m, h) || o < h)) continue;
    const auto fv = m.half_face_vertices(h);
    note(misalignment(m, p, m.half_face_tet(h), fv, 2));
  }
  for (int e = 0; e < static_cast<int>(m.edges.size()); ++e)
    if (on_feature_curve(m, e)) note(misalignment(m, p, edge_fan(m, e).tets.front(), m.edges[e], 1));
  r.aligned = r.misaligned == 0;
}

// The dihedral angle of the image of tetrahedron t at its edge {a, b}.
double image_dihedral(const TetMesh& m, const ParamMap& p, int t, int a, int b) {
  int o[2], n = 0;
  for (int k = 0; k < 4; ++k)
    if (m.tets[t][k] != a && m.tets[t][k] != b) o[n++] = k;
  const auto& u = p.u[t];
  return wedge_angle(from_eigen(u[slot_of(m, t, a)]), from_eigen(u[slot_of(m, t, b)]), from_eigen(u[o[0]]),
                     from_eigen(u[o[1]]));
}

void check_topology(const TetMesh& m, const std::vector<EdgeType>& types, const ParamMap& p,
                    const MapValidityOptions& o, MapValidity& r) {
  for (int e = 0; e < static_cast<int>(m.edges.size()); ++e) {
    const EdgeFan fan = edge_fan(m, e);
    if (fan.size() == 0) continue;
    double angle = 0;
    for (int t : fan.tets) angle += image_dihedral(m, p, t, m.edges[e][0], m.edges[e][1]);
    const EdgeType& ty = types[e];
    ++r.edges_compared;
    r.singular_edges_compared += ty.kind != EdgeKind::regular || (ty.boundary && ty.valence != 2);
    if (ty.kind != EdgeKind::compound && std::abs(angle - ty.valence * std::numbers::pi / 2) <= o.angle_tolerance)
      continue;
    r.index_changes.push_back({e, ty.boundary, ty.kind, ty.valence, angle / (std::numbers::pi / 2)});
  }
  r.topology_reproduced = r.index_changes.empty();
}

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

}  // namespace

MapValidity check_map(const TetMesh& m, const std::vector<EdgeType>& types, const ParamMap& p,
                      const std::vector<FaceTransition>& transitions, const MapValidityOptions& o) {
  MapValidity r;
  double longest = 0;
  for (const auto& e : m.edges) longest = std::max(longest, norm(sub(m.points[e[1]], m.points[e[0]])));
  r.tolerance = o.conformity * longest;
  check_injective(m, p, o, r);
  for (const FaceTransition& ft : transitions)
    if (ft.spread > r.max_spread) r.max_spread = ft.spread, r.worst_face = ft.half_face;
  r.conforming = r.max_spread <= r.tolerance;
  check_aligned(m, p, r);
  check_topology(m, types, p, o, r);
  r.valid = r.injective && r.conforming && r.aligned && r.topology_reproduced;
  std::vector<std::string> why;
  if (!r.injective)
    why.push_back(std::to_string(r.flipped) + " tetrahedra not positive (first " + tet_name(r.flipped_tets.front()) +
                  ", min det J " + fmt(r.min_det) + ")");
  if (!r.conforming)
    why.push_back("not conforming across " + half_face_name(r.worst_face) + " (translation spread " + fmt(r.max_spread) +
                  " > " + fmt(r.tolerance) + ")");
  if (!r.aligned) why.push_back(std::to_string(r.misaligned) + " boundary or feature elements off their planes or axes");
  if (!r.topology_reproduced) {
    const IndexChange& c = r.index_changes.front();
    why.push_back(std::to_string(r.index_changes.size()) + " index changes (first " + edge_name(c.edge) + ": field valence " +
                  std::to_string(c.field_valence) + (c.kind == EdgeKind::compound ? " (compound)" : "") +
                  ", map angle " + fmt(c.map_quarter_turns) + " x pi/2)");
  }
  for (std::size_t k = 0; k < why.size(); ++k) r.failure += (k ? "; " : "") + why[k];
  return r;
}

}  // namespace hexable
