#include "core/repair/geometric/vertex_freedom.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/mesh/feature_tags.h"
#include "core/mesh/tet_edit.h"

namespace hexable {

namespace {

// Unit vectors closer than this (|u x w|) count as parallel: planarity and collinearity are
// judged on the model's flat and straight parts, whose points are exact or printed to ~1e-6.
constexpr double kParallel = 1e-9;

bool parallel(const Vec3& u, const Vec3& w) { return norm(cross(u, w)) < kParallel; }

// The surface faces at v by surface: a tag, or -2 for untagged boundary faces. Each entry holds
// the unit normals of the faces (an interior surface lists both sides; parallel either way).
std::map<int, std::vector<Vec3>> surface_normals(const TetMesh& m, int v) {
  std::map<int, std::vector<Vec3>> out;
  for (int t : vertex_tets(m, v))
    for (int i = 0; i < 4; ++i) {
      const int h = half_face(t, i);
      if (m.tets[t][i] == v) continue;  // the face opposite v does not contain it
      const bool boundary = m.opposite[h] < 0;
      if (!boundary && !on_feature_surface(m, h)) continue;
      out[on_feature_surface(m, h) ? m.tags.half_face[h] : -2].push_back(m.half_face_normal(h));
    }
  return out;
}

bool all_parallel(const std::vector<Vec3>& normals) {
  return std::all_of(normals.begin(), normals.end(), [&](const Vec3& n) { return parallel(n, normals.front()); });
}

VertexFreedom freedom_of(const TetMesh& m, int v) {
  VertexFreedom f;
  if (m.vert_offset[v] == m.vert_offset[v + 1] || is_feature_point(m, v)) return {Freedom::fixed};
  std::vector<int> curve;
  for (int e : vertex_edges(m, v))
    if (on_feature_curve(m, e)) curve.push_back(m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0]);
  const std::map<int, std::vector<Vec3>> surfaces = surface_normals(m, v);
  for (const auto& [tag, normals] : surfaces)
    if (!all_parallel(normals)) return {Freedom::fixed};
  if (!curve.empty()) {
    if (curve.size() != 2) return {Freedom::fixed};  // an end or a junction of curves
    const Vec3 u = unit(sub(m.points[curve[0]], m.points[v])), w = unit(sub(m.points[curve[1]], m.points[v]));
    if (!parallel(u, w) || dot(u, w) > 0) return {Freedom::fixed};
    // Each surface at v must contain the line, or moving along it would bend the surface.
    for (const auto& [tag, normals] : surfaces)
      if (std::abs(dot(normals.front(), u)) > kParallel) return {Freedom::fixed};
    f.kind = Freedom::line;
    f.direction = u;
    f.ends[0] = curve[0], f.ends[1] = curve[1];
    return f;
  }
  if (surfaces.empty()) return f;
  // Off curves, one surface meets v (two would meet along a curve); a boundary vertex of an
  // untagged mesh may list the boundary and a tag: all faces must then share one plane.
  std::vector<Vec3> all;
  for (const auto& [tag, normals] : surfaces) all.insert(all.end(), normals.begin(), normals.end());
  if (!all_parallel(all)) return {Freedom::fixed};
  f.kind = Freedom::plane;
  f.direction = all.front();
  return f;
}

}  // namespace

const char* freedom_name(Freedom f) {
  switch (f) {
    case Freedom::fixed: return "fixed";
    case Freedom::line: return "line";
    case Freedom::plane: return "plane";
    case Freedom::free: return "free";
  }
  return "?";
}

std::vector<VertexFreedom> vertex_freedoms(const TetMesh& m) {
  std::vector<VertexFreedom> out(m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) out[v] = freedom_of(m, v);
  return out;
}

Vec3 allowed_displacement(const VertexFreedom& f, const Vec3& d) {
  const Vec3& u = f.direction;
  switch (f.kind) {
    case Freedom::fixed: return {0, 0, 0};
    case Freedom::line: {
      const double s = dot(d, u);
      return {s * u[0], s * u[1], s * u[2]};
    }
    case Freedom::plane: {
      const double s = dot(d, u);
      return {d[0] - s * u[0], d[1] - s * u[1], d[2] - s * u[2]};
    }
    case Freedom::free: return d;
  }
  return d;
}

bool allowed_position(const TetMesh& m, const VertexFreedom& f, const Vec3& p, const Vec3& x) {
  const Vec3 d = sub(x, p);
  const double scale = 1e-9 * std::max(1.0, norm(p));
  switch (f.kind) {
    case Freedom::fixed: return norm(d) <= scale;
    case Freedom::plane: return std::abs(dot(d, f.direction)) <= scale;
    case Freedom::line: {
      if (norm(cross(d, f.direction)) > scale) return false;
      const Vec3 &a = m.points[f.ends[0]], &b = m.points[f.ends[1]];
      return dot(sub(x, a), sub(b, a)) > 0 && dot(sub(x, b), sub(a, b)) > 0;
    }
    case Freedom::free: return true;
  }
  return false;
}

}  // namespace hexable
