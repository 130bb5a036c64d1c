#include "core/field/frames/field_frames.h"

#include <cmath>

#include "core/field/edge_type.h"
#include "core/field/frames/winding_targets.h"

namespace hexable {

namespace {

bool constrained_face(const TetMesh& m, int h) {
  return m.opposite[h] < 0 || (!m.tags.half_face.empty() && m.tags.half_face[h] >= 0);
}

bool face_has_edge(const TetMesh& m, int h, const std::array<int, 2>& e) {
  const auto v = m.half_face_vertices(h);
  auto in = [&](int x) { return x == v[0] || x == v[1] || x == v[2]; };
  return in(e[0]) && in(e[1]);
}

Vec3 edge_vector(const TetMesh& m, int e) {
  const Vec3 &a = m.points[m.edges[e][0]], &b = m.points[m.edges[e][1]];
  return unit({b[0] - a[0], b[1] - a[1], b[2] - a[2]});
}

// The frame axis of a boundary singular edge in the chart of each fan tetrahedron (fan order):
// from the tetrahedron EdgeType names (the last), backward along the open fan.
std::vector<Dir> boundary_fan_axes(const TetMesh& m, const OctField& f, int e, const EdgeType& type) {
  const int off = m.fan_offset[e], n = m.fan_size(e);
  std::vector<Dir> d(n);
  int start = 0;
  while (m.fan_tets[off + start] != type.axis_tet) ++start;
  d[start] = type.axis;
  for (int k = start - 1; k >= 0; --k) d[k] = f.matching[m.fan_exit[off + k]].inverse().apply(d[k + 1]);
  for (int k = start + 1; k < n; ++k) d[k] = f.matching[m.fan_exit[off + k - 1]].apply(d[k - 1]);
  return d;
}

// Aligns tetrahedron t's frame axis `axis` (a Dir of its chart) to the unit world direction d.
void add(TetAlignment& a, Dir axis, const Vec3& d) {
  const double s = dir_sign(axis);
  a.axes[a.count++] = {dir_axis(axis), {s * d[0], s * d[1], s * d[2]}};
}

}  // namespace

FieldFrameInputs field_frame_constraints(const TetMesh& m, const OctField& f) {
  FieldFrameInputs in;
  const int n = m.num_tets();
  FrameConstraints& c = in.constraints;
  c.tets.assign(n, {});
  std::vector<int> normal_face(n, -1);
  for (int t = 0; t < n; ++t)
    for (int i = 0; i < 4; ++i) {
      const int h = 4 * t + i;
      if (!constrained_face(m, h)) continue;
      const Vec3 nv = m.half_face_normal(h);
      TetAlignment& a = c.tets[t];
      if (!std::isfinite(nv[0] + nv[1] + nv[2])) {  // a face of zero area has no normal to align to
        ++in.unaligned_faces;
        continue;
      }
      if (a.count == 1 && std::abs(dot(nv, a.axes[0].direction)) > 1e-9) {
        ++in.unaligned_faces;
        continue;
      }
      Dir d = closest_dir(rotate_inverse(f.frames[t], nv));
      if (a.count == 1 && dir_axis(d) == a.axes[0].axis) {
        ++in.unaligned_faces;  // orthogonal normals on one axis: the frames are too far off to tell
        continue;
      }
      if (a.count == 2) {
        ++in.unaligned_faces;
        continue;
      }
      if (a.count == 0) normal_face[t] = h;
      add(a, d, nv);
    }
  const std::vector<EdgeType> types = edge_types(m, f);
  WindingTargets w = winding_targets(m, f, types);
  c.holonomy = std::move(w.holonomy);
  in.free_edges = w.free_edges;
  in.flipped_edges = w.flipped_edges;
  in.unpaired_vertices = std::move(w.unpaired_vertices);
  for (int e = 0; e < m.num_edges(); ++e) {
    const EdgeType& ty = types[e];
    if (!ty.boundary) continue;
    const bool singular = ty.kind == EdgeKind::admissible && ty.index4 != 0;
    const bool curve = !m.tags.edge.empty() && m.tags.edge[e] >= 0;
    if (!singular && !curve) continue;
    const Vec3 ev = edge_vector(m, e);
    if (!std::isfinite(ev[0] + ev[1] + ev[2])) continue;  // an edge of zero length has no direction
    const std::vector<Dir> axes = singular ? boundary_fan_axes(m, f, e, ty) : std::vector<Dir>{};
    for (int k = 0; k < m.fan_size(e); ++k) {
      const int t = m.fan_tets[m.fan_offset[e] + k];
      TetAlignment& a = c.tets[t];
      if (a.count != 1 || normal_face[t] < 0 || !face_has_edge(m, normal_face[t], m.edges[e])) continue;
      Dir d = singular ? axes[k] : Dir::PosX;
      if (!singular) {  // nearest to the edge among the axes orthogonal to the normal's
        const Vec3 ce = rotate_inverse(f.frames[t], ev);
        double best = -1;
        for (int k2 = 0; k2 < 6; ++k2) {
          const Dir x = static_cast<Dir>(k2);
          const double s = dot(dir_vector(x), ce);
          if (dir_axis(x) != a.axes[0].axis && s > best) best = s, d = x;
        }
      }
      if (dir_axis(d) == a.axes[0].axis) continue;  // the edge's axis is the normal's: no alignment
      add(a, d, ev);
      ++in.aligned_edge_tets;
    }
  }
  for (const TetAlignment& a : c.tets) in.aligned_normal_tets += a.count > 0;
  return in;
}

FixedFrameStats recompute_frames(const TetMesh& m, OctField& f, const FixedFrameOptions& o, FieldFrameInputs* inputs) {
  FieldFrameInputs in = field_frame_constraints(m, f);
  FixedFrameStats st;
  f.frames = frames_for_fixed_matchings(m, f.matching, in.constraints, o, &st);
  if (inputs) *inputs = std::move(in);
  return st;
}

}  // namespace hexable
