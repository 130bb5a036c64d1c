#include "core/merge/frames/field_frames.h"

#include <algorithm>

#include "core/field/edge_type.h"
#include "core/merge/frames/frames.h"
#include "core/util/rotation.h"

namespace hexable {

namespace {

constexpr int kNone = -1;

struct EdgeAxis {
  int edge = kNone;
  Dir axis = kEdgeAxis;  // the edge's frame axis, oriented edges[e][0] -> edges[e][1]
};

// The axis of admissible edge e in the chart of every fan tetrahedron, in fan order: from the
// tetrahedron EdgeType names, forward around an interior fan, backward along a boundary one.
std::vector<Dir> fan_axes(const TetMesh& m, const OctField& f, int e, const EdgeType& type) {
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  std::vector<Dir> d(n);
  int start = 0;
  while (fan.tets[start] != type.axis_tet) ++start;
  d[start] = type.axis;
  if (type.boundary) {
    for (int k = start - 1; k >= 0; --k) d[k] = f.matching[fan.exits[k]].inverse().apply(d[k + 1]);
  } else {
    for (int s = 0; s + 1 < n; ++s) {
      const int k = (start + s) % n;
      d[(k + 1) % n] = f.matching[fan.exits[k]].apply(d[k]);
    }
  }
  return d;
}

bool face_has_edge(const TetMesh& m, int h, const std::array<int, 2>& e) {
  const auto v = m.half_face_vertices(h);
  auto in = [&](int x) { return x == v[0] || x == v[1] || x == v[2]; };
  return in(e[0]) && in(e[1]);
}

}  // namespace

int interior_face_count(const TetMesh& m) {
  return (m.num_half_faces() - static_cast<int>(std::count(m.opposite.begin(), m.opposite.end(), -1))) / 2;
}

MatchedFrames frames_for_matchings(const TetMesh& m, OctField& f) {
  MatchedFrames out;
  const int n = m.num_tets();
  out.interior_faces = interior_face_count(m);
  out.disagreeing_before = frame_disagreements(m, f);
  const std::vector<EdgeType> types = edge_types(m, f);
  MergeProblem p;
  p.mesh = m;
  p.index4.assign(m.num_edges(), 0);
  p.tet_edge.assign(n, kNone);
  p.tet_boundary.assign(n, kNone);
  std::vector<int> normal(n, kNone);  // Dir of the boundary normal's frame axis
  for (int t = 0; t < n; ++t)
    for (int i = 0; i < 4 && p.tet_boundary[t] < 0; ++i)
      if (m.opposite[half_face(t, i)] < 0) {
        p.tet_boundary[t] = half_face(t, i);
        normal[t] = static_cast<int>(closest_dir(rotate_inverse(f.frames[t], m.half_face_normal(half_face(t, i)))));
      }
  // Edge axes per tetrahedron; the first fan tetrahedron of an interior edge claims it first.
  std::vector<EdgeAxis> chosen(n);
  auto offer = [&](int t, int e, Dir d) {
    if (chosen[t].edge != kNone) return;
    if (normal[t] != kNone && dir_axis(d) == dir_axis(static_cast<Dir>(normal[t]))) return;
    chosen[t] = {e, d};
  };
  std::vector<std::vector<Dir>> axes(m.num_edges());
  for (int e = 0; e < m.num_edges(); ++e)
    if (types[e].kind == EdgeKind::admissible && types[e].index4 != 0) axes[e] = fan_axes(m, f, e, types[e]);
  for (int pass = 0; pass < 2; ++pass)
    for (int e = 0; e < m.num_edges(); ++e) {
      if (axes[e].empty()) continue;
      const EdgeFan fan = edge_fan(m, e);
      if (pass == 0 && !types[e].boundary) offer(fan.tets[0], e, axes[e][0]);
      if (pass == 1)
        for (int k = 0; k < m.fan_size(e); ++k) offer(fan.tets[k], e, axes[e][k]);
    }
  std::vector<Oct> gauge(n);
  for (int t = 0; t < n; ++t) {
    const bool edge = chosen[t].edge != kNone, boundary = normal[t] != kNone;
    if (edge && boundary)
      gauge[t] = map_axes(chosen[t].axis, kEdgeAxis, static_cast<Dir>(normal[t]), kNormalAxis);
    else if (edge)
      gauge[t] = map_axes(chosen[t].axis, kEdgeAxis);
    else if (boundary)
      gauge[t] = map_axes(static_cast<Dir>(normal[t]), kNormalAxis);
    // Only edges in the boundary face are aligned: interior arcs of a repaired field need not be
    // flow aligned (7.2.2, D2), and pulling u onto them fights the matchings (measured:
    // docs/performance.md, "Frames for repaired matchings").
    if (edge && boundary && face_has_edge(m, p.tet_boundary[t], m.edges[chosen[t].edge])) {
      p.tet_edge[t] = chosen[t].edge;
      ++out.aligned_edge_tets;
    }
    out.aligned_normal_tets += boundary;
  }
  for (int e = 0; e < m.num_edges(); ++e) {
    if (axes[e].empty() || types[e].boundary) continue;
    const Dir first = gauge[edge_fan(m, e).tets[0]].apply(axes[e][0]);
    p.index4[e] = first == Dir::NegX ? -types[e].index4 : types[e].index4;
  }
  const OctField gauged = change_gauge(m, f, gauge);
  FrameStats stats;
  const std::vector<Quat> q = eigen_frames(p, gauged.matching, {}, &stats);
  for (int t = 0; t < n; ++t) f.frames[t] = quat_mul(q[t], gauge[t].quaternion());
  out.energy = stats.energy;
  out.disagreeing_after = frame_disagreements(m, f);
  return out;
}

}  // namespace hexable
