#include "core/field/sh/feature_constraints.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <span>

#include "core/mesh/feature_tags.h"
#include "core/util/rotation.h"
#include "core/util/error.h"
#include "core/util/union_find.h"

namespace hexable::sh {

const char* constraint_kind_name(ConstraintKind k) {
  static const char* names[] = {"free", "normal", "tangent", "corner"};
  return names[static_cast<int>(k)];
}

bool is_feature_half_face(const TetMesh& m, int h) { return m.opposite[h] < 0 || on_feature_surface(m, h); }

std::vector<int> feature_half_faces(const TetMesh& m, int t) {
  std::vector<int> out;
  for (int i = 0; i < 4; ++i)
    if (is_feature_half_face(m, half_face(t, i))) out.push_back(half_face(t, i));
  return out;
}

namespace {

// Compressed lists: items of key k are at items[offset[k] .. offset[k+1]).
struct Lists {
  std::vector<int> offset, items;
  template <class F>
  static Lists build(int keys, int n, F&& keys_of) {  // keys_of(i, emit) calls emit(key) per key of i
    Lists l;
    l.offset.assign(keys + 1, 0);
    for (int i = 0; i < n; ++i) keys_of(i, [&](int k) { ++l.offset[k + 1]; });
    for (int k = 0; k < keys; ++k) l.offset[k + 1] += l.offset[k];
    l.items.resize(l.offset[keys]);
    std::vector<int> fill(l.offset.begin(), l.offset.end() - 1);
    for (int i = 0; i < n; ++i) keys_of(i, [&](int k) { l.items[fill[k]++] = i; });
    return l;
  }
  std::span<const int> of(int k) const { return {items.data() + offset[k], items.data() + offset[k + 1]}; }
};

Vec3 scaled(const Vec3& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

}  // namespace

FeatureConstraints feature_constraints(const TetMesh& m, const ConstraintOptions& o) {
  FeatureConstraints out;
  for (const auto& t : m.tets)
    for (int v : t)
      for (double x : m.points[v])
        if (!std::isfinite(x)) throw Error(vert_name(v) + ": non-finite coordinates");
  out.untagged = std::none_of(m.tags.half_face.begin(), m.tags.half_face.end(), [](int t) { return t >= 0; });
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (is_feature_half_face(m, h) && (m.opposite[h] < 0 || h < m.opposite[h])) out.feature_faces.push_back(h);
  const int nf = static_cast<int>(out.feature_faces.size());

  // Area vectors and the three edges of each feature triangle.
  std::vector<Vec3> normal(nf);
  std::vector<double> area(nf);
  std::vector<std::array<int, 3>> face_edges(nf);
  for (int f = 0; f < nf; ++f) {
    const int h = out.feature_faces[f], t = h / 4, i = h % 4;
    const auto v = m.half_face_vertices(h);
    const Vec3 c = cross(sub(m.points[v[1]], m.points[v[0]]), sub(m.points[v[2]], m.points[v[0]]));
    const double l = norm(c), scale = std::max({dot(sub(m.points[v[1]], m.points[v[0]]), sub(m.points[v[1]], m.points[v[0]])),
                                                dot(sub(m.points[v[2]], m.points[v[0]]), sub(m.points[v[2]], m.points[v[0]]))});
    if (!(l > 1e-14 * scale))
      throw Error(half_face_name(h) + " (" + tet_name(t) + "): degenerate feature triangle (zero area)");
    normal[f] = scaled(c, 1 / l);
    area[f] = l / 2;
    int k = 0;
    for (int le = 0; le < 6; ++le)
      if (kTetEdge[le][0] != i && kTetEdge[le][1] != i) face_edges[f][k++] = m.tet_edges[t][le];
  }
  const Lists at_edge = Lists::build(m.num_edges(), nf, [&](int f, auto emit) {
    for (int e : face_edges[f]) emit(e);
  });
  const double cos_crease = std::cos(o.crease_deg * std::numbers::pi / 180);
  out.crease.assign(m.num_edges(), 0);
  for (int e = 0; e < m.num_edges(); ++e) {
    const auto fs = at_edge.of(e);
    for (std::size_t a = 0; a < fs.size() && !out.crease[e]; ++a)
      for (std::size_t b = a + 1; b < fs.size(); ++b)
        if (std::abs(dot(normal[fs[a]], normal[fs[b]])) < cos_crease) out.crease[e] = 1;
    out.crease_edges += out.crease[e];
    if (on_feature_curve(m, e)) {
      ++out.curve_edges;
      out.seam_edges += !out.crease[e];
    }
  }

  const Lists at_vertex = Lists::build(m.num_vertices(), nf, [&](int f, auto emit) {
    for (int v : m.half_face_vertices(out.feature_faces[f])) emit(v);
  });
  const double cos_contra = std::cos(o.contradiction_deg * std::numbers::pi / 180);
  const double min_sin = std::sin(o.crease_deg * std::numbers::pi / 360);
  out.vertex.assign(m.num_vertices(), {});
  for (int v = 0; v < m.num_vertices(); ++v) {
    const auto fs = at_vertex.of(v);
    if (fs.empty()) continue;
    const int k = static_cast<int>(fs.size());
    std::vector<int> parent(k);
    std::iota(parent.begin(), parent.end(), 0);
    for (int a = 0; a < k; ++a)
      for (int b = a + 1; b < k; ++b)
        for (int e : face_edges[fs[a]]) {
          const auto& ev = m.edges[e];
          const bool shared = std::find(face_edges[fs[b]].begin(), face_edges[fs[b]].end(), e) != face_edges[fs[b]].end();
          if (shared && (ev[0] == v || ev[1] == v) && !out.crease[e]) parent[find_root(parent, b)] = find_root(parent, a);
        }
    // Sector normals, area-weighted, each triangle's line oriented like the sector's first one.
    std::vector<int> root_sector(k, -1);
    std::vector<Vec3> sector;
    std::vector<Vec3> first;
    for (int a = 0; a < k; ++a) {
      const int r = find_root(parent, a);
      if (root_sector[r] < 0) {
        root_sector[r] = static_cast<int>(sector.size());
        sector.push_back({0, 0, 0});
        first.push_back(normal[fs[a]]);
      }
      const int s = root_sector[r];
      const double sign = dot(normal[fs[a]], first[s]) < 0 ? -1 : 1;
      sector[s] = add(sector[s], scaled(normal[fs[a]], sign * area[fs[a]]));
    }
    for (Vec3& n : sector) n = unit(n);
    VertexConstraint& c = out.vertex[v];
    if (sector.size() == 2) {
      const Vec3 t = cross(sector[0], sector[1]);
      if (norm(t) > min_sin) {
        c.kind = ConstraintKind::tangent;
        c.axis = unit(t);
      } else {
        c.kind = ConstraintKind::normal;
        c.axis = unit(add(sector[0], scaled(sector[1], dot(sector[0], sector[1]) < 0 ? -1 : 1)));
      }
    } else if (sector.size() == 1) {
      c.kind = ConstraintKind::normal;
      c.axis = sector[0];
    } else {
      c.kind = ConstraintKind::corner;
      // Ties (a prism corner: two pairs at 90 degrees) keep the first pair in sector order, which
      // is topological, so rounding cannot pick another frame when the mesh is rotated.
      std::size_t bi = 0, bj = 1;
      for (std::size_t i = 0; i < sector.size(); ++i)
        for (std::size_t j = i + 1; j < sector.size(); ++j)
          if (std::abs(dot(sector[i], sector[j])) < std::abs(dot(sector[bi], sector[bj])) - 1e-9) bi = i, bj = j;
      const Vec3 a1 = sector[bi];
      const Vec3 a2 = unit(sub(sector[bj], scaled(a1, dot(sector[bj], a1))));
      const Vec3 a3 = cross(a1, a2);
      c.frame = matrix_to_quat({{{a1[0], a2[0], a3[0]}, {a1[1], a2[1], a3[1]}, {a1[2], a2[2], a3[2]}}});
      for (const Vec3& n : sector)
        if (std::max({std::abs(dot(n, a1)), std::abs(dot(n, a2)), std::abs(dot(n, a3))}) < cos_contra) {
          ++out.contradictory_corners;
          break;
        }
    }
  }
  for (const VertexConstraint& c : out.vertex) ++out.count[static_cast<int>(c.kind)];
  return out;
}

}  // namespace hexable::sh
