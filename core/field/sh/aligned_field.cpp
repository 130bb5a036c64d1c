#include "core/field/sh/aligned_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "core/field/edge_type.h"
#include "core/field/sh/sh_frame.h"
#include "core/mesh/feature_tags.h"
#include "core/mesh/tet_edit.h"
#include "core/util/rotation.h"

namespace hexable::sh {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Angle between a direction and the nearest axis of a frame, computed as atan2(sin, cos) so that
// tiny angles keep their precision.
double axis_angle_deg(const Quat& frame, const Vec3& d) {
  const Vec3 u = rotate_inverse(frame, unit(d));
  int k = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(u[a]) > std::abs(u[k])) k = a;
  double s = 0;
  for (int a = 0; a < 3; ++a)
    if (a != k) s += u[a] * u[a];
  return std::atan2(std::sqrt(s), std::abs(u[k])) * 180 / std::numbers::pi;
}

void add_angle(AlignmentStats& s, double deg) {
  s.max_deg = std::max(s.max_deg, deg);
  s.mean_deg += deg;
  ++s.count;
}

void finish(AlignmentStats& s) {
  if (s.count) s.mean_deg /= s.count;
}

// The first crease edge of half-face h (local edge order), or -1.
int face_crease(const TetMesh& m, const FeatureConstraints& c, int h) {
  const int t = h / 4, i = h % 4;
  for (int k = 0; k < 6; ++k)
    if (kTetEdge[k][0] != i && kTetEdge[k][1] != i && c.crease[m.tet_edges[t][k]]) return m.tet_edges[t][k];
  return -1;
}

}  // namespace

std::vector<int> singular_edges(const TetMesh& m, const std::vector<EdgeType>& types) {
  std::vector<int> out;
  for (int e = 0; e < m.num_edges(); ++e) {
    const EdgeType& t = types[e];
    if (t.kind == EdgeKind::compound) {
      out.push_back(e);
    } else if (!t.boundary) {
      if (t.index4 != 0) out.push_back(e);
    } else {
      double angle = 0;
      for (int x : edge_fan(m, e).tets) angle += dihedral(m, x, m.edges[e][0], m.edges[e][1]);
      const int geometric = std::max(1, static_cast<int>(std::lround(angle / (std::numbers::pi / 2))));
      if (t.valence != geometric) out.push_back(e);
    }
  }
  return out;
}

int split_feature_tets(TetMesh& m, int max_rounds, int* unresolved) {
  int splits = 0;
  for (int round = 0;; ++round) {
    std::vector<int> edges;
    int left = 0;
    for (int t = 0; t < m.num_tets(); ++t) {
      const std::vector<int> f = feature_half_faces(m, t);
      if (f.size() < 2) continue;
      ++left;
      // Faces opposite local vertices i and j share the edge of the other two; the split edge
      // joins i and j, the vertices each face lacks.
      const int i = f[0] % 4, j = f[1] % 4;
      for (int k = 0; k < 6; ++k)
        if ((kTetEdge[k][0] == i && kTetEdge[k][1] == j) || (kTetEdge[k][0] == j && kTetEdge[k][1] == i))
          edges.push_back(m.tet_edges[t][k]);
    }
    if (edges.empty() || round == max_rounds) {
      if (unresolved) *unresolved = left;
      return splits;
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    m = split_edges(m, edges).mesh;
    splits += static_cast<int>(edges.size());
  }
}

AlignmentStats face_alignment(const TetMesh& m, const std::vector<Quat>& frames, const FeatureConstraints& c) {
  AlignmentStats s;
  for (int h : c.feature_faces) {
    const Vec3 n = m.half_face_normal(h);
    add_angle(s, axis_angle_deg(frames[h / 4], n));
    if (m.opposite[h] >= 0) add_angle(s, axis_angle_deg(frames[m.opposite[h] / 4], n));
  }
  finish(s);
  return s;
}

AlignmentStats curve_alignment(const TetMesh& m, const std::vector<Quat>& frames, const FeatureConstraints& c) {
  AlignmentStats s;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (!on_feature_curve(m, e) || !c.crease[e]) continue;
    const Vec3 d = sub(m.points[m.edges[e][1]], m.points[m.edges[e][0]]);
    for (int t : edge_fan(m, e).tets) {
      for (int h : feature_half_faces(m, t)) {
        const auto fv = m.half_face_vertices(h);
        if (std::count(fv.begin(), fv.end(), m.edges[e][0]) && std::count(fv.begin(), fv.end(), m.edges[e][1])) {
          add_angle(s, axis_angle_deg(frames[t], d));
          break;
        }
      }
    }
  }
  finish(s);
  return s;
}

std::vector<Quat> tet_frames(const TetMesh& m, const FeatureConstraints& c, const std::vector<Quat>& vf) {
  std::vector<Quat> frames(m.num_tets());
#pragma omp parallel for schedule(static) if (m.num_tets() > 20000)
  for (int t = 0; t < m.num_tets(); ++t) {
    Coeffs q = Coeffs::Zero();
    std::array<Quat, 4> seeds;
    for (int i = 0; i < 4; ++i) {
      seeds[i] = vf[m.tets[t][i]];
      q += frame_coeffs(seeds[i]);
    }
    const std::vector<int> f = feature_half_faces(m, t);
    if (f.empty()) {
      int best = 0;
      for (int i = 1; i < 4; ++i)
        if (q.dot(frame_coeffs(seeds[i])) > q.dot(frame_coeffs(seeds[best]))) best = i;
      frames[t] = q.norm() > 1e-12 ? project(q, std::span<const Quat>(&seeds[best], 1)).frame : seeds[0];
      continue;
    }
    const Vec3 n = m.half_face_normal(f[0]);
    const int e = face_crease(m, c, f[0]);
    if (e < 0) {
      const AxisFrames a = axis_frames(n);
      frames[t] = axis_frame(a, nearest_axis_angle(a, q));
    } else {
      // The crease segment lies in the face, so it is exactly orthogonal to n but for rounding.
      Vec3 d = sub(m.points[m.edges[e][1]], m.points[m.edges[e][0]]);
      d = unit(sub(d, {n[0] * dot(d, n), n[1] * dot(d, n), n[2] * dot(d, n)}));
      const Vec3 b = cross(n, d);
      frames[t] = matrix_to_quat({{{d[0], b[0], n[0]}, {d[1], b[1], n[1]}, {d[2], b[2], n[2]}}});
    }
  }
  return frames;
}

AlignedField aligned_field(const TetMesh& input, const AlignedOptions& o) {
  AlignedField out;
  auto say = [&](const std::string& s) {
    if (o.smooth.progress) o.smooth.progress(s);
  };
  auto t0 = Clock::now();
  out.mesh = input;
  out.splits = split_feature_tets(out.mesh, o.max_split_rounds, &out.unresolved_tets);
  out.seconds_split = since(t0);
  say(std::to_string(out.splits) + " edge splits, " + std::to_string(out.mesh.num_tets()) + " tetrahedra");
  t0 = Clock::now();
  out.constraints = feature_constraints(out.mesh, o.constraints);
  out.seconds_constraints = since(t0);
  const TetMesh& m = out.mesh;
  const std::vector<Quat> vf = smooth_vertex_frames(m, out.constraints, o.smooth, &out.smooth);
  t0 = Clock::now();
  out.field = field_from_frames(m, tet_frames(m, out.constraints, vf));
  out.seconds_cells = since(t0);
  return out;
}

}  // namespace hexable::sh
