#include "core/repair/defects/zipper_zip.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/feature_tags.h"
#include "core/repair/edits/arc_zip.h"
#include "core/repair/check/meshability.h"

namespace hexable {

namespace {

double dist(const TetMesh& m, int a, int b) {
  double s = 0;
  for (int k = 0; k < 3; ++k) s += (m.points[a][k] - m.points[b][k]) * (m.points[a][k] - m.points[b][k]);
  return std::sqrt(s);
}

}  // namespace

std::vector<std::vector<int>> arcs_from(const FieldGraph& g, int p) {
  std::vector<std::vector<int>> arcs;
  for (const SingularArc& a : g.arcs) {
    if (a.closed || a.boundary) continue;
    const auto v = g.vertices(a);
    if (v.front() != p && v.back() != p) continue;
    std::vector<int> out(v.begin(), v.end());
    if (out.front() != p) std::reverse(out.begin(), out.end());
    arcs.push_back(std::move(out));
  }
  return arcs;
}

std::vector<std::vector<int>> zipper_arcs(const FieldGraph& g, int p, std::string& reason) {
  std::vector<std::vector<int>> arcs = arcs_from(g, p);
  if (arcs.size() == 2) return arcs;
  reason = vert_name(p) + ": " + std::to_string(arcs.size()) + " interior arcs end here, a fundamental zipper node has 2";
  return {};
}

RepairOutcome zip_zipper_node(const TetMesh& m, OctField& f, const FieldGraph& g, int p, int max_triangles) {
  RepairOutcome out;
  const std::vector<std::vector<int>> arcs = zipper_arcs(g, p, out.reason);
  if (arcs.empty()) return out;
  const std::vector<int>& A = arcs[0];
  const std::vector<int>& B = arcs[1];
  std::vector<int> disk;
  int h = oriented_half_face(m, p, A[1], B[1]);
  if (h < 0) {
    out.reason = vert_name(p) + ": its two arcs do not span a triangle at the node";
    return out;
  }
  disk.push_back(h);
  std::size_t i = 1, j = 1;
  const std::size_t n = A.size() - 1, k = B.size() - 1;
  while ((i < n || j < k) && static_cast<int>(disk.size()) < max_triangles) {
    if (i < n && j < k && A[i + 1] == B[j + 1]) {  // the arcs meet again: close the strip
      h = oriented_half_face(m, B[j], A[i], A[i + 1]);
      if (h < 0) break;
      disk.push_back(h);
      i = n, j = k;
      break;
    }
    const int ha = i < n ? oriented_half_face(m, B[j], A[i], A[i + 1]) : -1;
    const int hb = j < k ? oriented_half_face(m, B[j], A[i], B[j + 1]) : -1;
    if (ha < 0 && hb < 0) break;
    const bool take_a = ha >= 0 && (hb < 0 || dist(m, A[i + 1], B[j]) <= dist(m, A[i], B[j + 1]));
    disk.push_back(take_a ? ha : hb);
    (take_a ? i : j) += 1;
  }
  if (i < n || j < k) {
    out.reason = vert_name(p) + ": no strip of triangles between its arcs (stopped after " +
                 std::to_string(disk.size()) + " triangles)";
    return out;
  }
  for (int x : disk)
    if (on_feature_surface(m, x)) {
      out.reason = vert_name(p) + ": the strip between its arcs crosses feature face " + half_face_name(x);
      return out;
    }
  std::vector<Oct> saved;
  for (int x : disk) saved.push_back(f.matching[x]);
  const TwistOutcome z = zip_arc(m, f, disk, find_edge(m, p, B[1]));
  if (!z.ok) {
    out.reason = vert_name(p) + ": " + z.failure;
    return out;
  }
  bool good = true;
  for (int e : z.changed_edges) {
    const EdgeType t = edge_type(m, f, e);
    good = good && edge_defect(m, f, e, t) == EdgeDefect::none;
  }
  for (const auto* arc : {&A, &B})
    for (std::size_t q = 0; q + 1 < arc->size(); ++q)
      good = good && edge_type(m, f, find_edge(m, (*arc)[q], (*arc)[q + 1])).kind == EdgeKind::regular;
  if (!good) {
    for (std::size_t q = 0; q < disk.size(); ++q) {
      f.matching[disk[q]] = saved[q];
      f.matching[m.opposite[disk[q]]] = saved[q].inverse();
    }
    out.reason = vert_name(p) + ": zipping its arcs leaves a non-meshable or singular edge";
    return out;
  }
  out.repaired = true;
  out.changed_edges = z.changed_edges;
  return out;
}

}  // namespace hexable
