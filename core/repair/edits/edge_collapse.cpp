#include "core/repair/edits/edge_collapse.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/tet_orientation.h"
#include "core/field/edge_type.h"
#include "core/mesh/feature_tags.h"
#include "core/repair/check/meshability.h"
#include "core/util/error.h"

namespace hexable {

namespace {

bool singular(const TetMesh& m, const OctField& f, int e) { return edge_type(m, f, e).kind != EdgeKind::regular; }

int kept_end(const TetMesh& m, const Collapse& c) {
  return m.edges[c.edge][0] == c.remove ? m.edges[c.edge][1] : m.edges[c.edge][0];
}

}  // namespace

int count_edge_defects(const TetMesh& m, const OctField& f, std::span<const int> edges) {
  int d = 0;
  for (int e : edges) d += edge_defect(m, f, e, edge_type(m, f, e)) != EdgeDefect::none;
  return d;
}

RepairOutcome split_mesh_edge(TetMesh& m, OctField& f, int e) {
  RepairOutcome out;
  if (refuse_edge_out_of_range(m, e, out)) return out;
  TetEdit edit = split_edges(m, {e});
  f = transfer_field(f, edit);
  m = std::move(edit.mesh);
  out.repaired = true;
  out.changed_edges = vertex_edges(m, edit.new_vertices[0]);
  return out;
}

std::string collapse_field_refusal(const TetMesh& m, const OctField& f, const Collapse& c) {
  if (c.edge < 0 || c.edge >= m.num_edges() || (m.edges[c.edge][0] != c.remove && m.edges[c.edge][1] != c.remove))
    return collapse_refusal(m, c);  // names the bad argument
  const int a = c.remove, b = kept_end(m, c);
  std::vector<int> third;
  for (int t : edge_fan(m, c.edge).tets)
    for (int x : m.tets[t])
      if (x != a && x != b) third.push_back(x);
  std::sort(third.begin(), third.end());
  third.erase(std::unique(third.begin(), third.end()), third.end());
  for (int x : third) {
    const int ea = find_edge(m, a, x), eb = find_edge(m, b, x);
    if (singular(m, f, ea) && singular(m, f, eb))
      return edge_name(c.edge) + " (" + vert_name(a) + " into " + vert_name(b) + "): merged edges " + edge_name(ea) +
             " and " + edge_name(eb) + " are both singular (their matchings disagree)";
  }
  return collapse_refusal(m, c);
}

RepairOutcome collapse_mesh_edge(TetMesh& m, OctField& f, const Collapse& c) {
  RepairOutcome out;
  out.reason = collapse_field_refusal(m, f, c);
  if (!out.reason.empty()) return out;
  const int b = kept_end(m, c);
  collapse_mesh_edges(m, f, {c});
  out.repaired = true;
  out.changed_edges = vertex_edges(m, b);
  return out;
}

void collapse_mesh_edges(TetMesh& m, OctField& f, const std::vector<Collapse>& collapses) {
  TetEdit edit = collapse_edges(m, collapses);
  f = transfer_field(f, edit);
  m = std::move(edit.mesh);
}

void validate_mesh_and_field(const TetMesh& m, const OctField& f) {
  validate(m);
  auto fail = [](const std::string& s) { throw Error("invalid mesh and field: " + s); };
  std::vector<int> used(m.num_vertices(), 0), boundary_faces(m.num_vertices(), 0);
  for (const auto& t : m.tets)
    for (int v : t) ++used[v];
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] < 0)
      for (int v : m.half_face_vertices(h)) ++boundary_faces[v];
  std::vector<int> degree(m.num_vertices(), 0);
  for (const auto& e : m.edges) ++degree[e[0]], ++degree[e[1]];
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (!used[v]) {
      if (is_feature_point(m, v)) fail(vert_name(v) + " is unused but tagged as a feature point");
      continue;
    }
    // Link of v: degree[v] vertices, (3 F + boundary faces) / 2 edges, F triangles.
    const int faces = (3 * used[v] + boundary_faces[v]) / 2;
    const int chi = degree[v] - faces + used[v];
    if (chi != (m.vertex_boundary[v] ? 1 : 2))
      fail(vert_name(v) + ": its link has Euler characteristic " + std::to_string(chi) +
           " (not a sphere or a disc: non-manifold vertex)");
  }
  const TetMesh fresh = build_tet_mesh_oriented(m.points, m.tets, nullptr, TetOrientation::kListed);
  if (fresh.opposite != m.opposite || fresh.edges != m.edges || fresh.fan_tets != m.fan_tets ||
      fresh.edge_boundary != m.edge_boundary || fresh.vertex_boundary != m.vertex_boundary)
    fail("the derived connectivity is out of date");
  validate(m, f);
  for (int t = 0; t < m.num_tets(); ++t) {
    const Quat& q = f.frames[t];
    if (!(std::abs(quat_dot(q, q) - 1) < 1e-9)) fail(tet_name(t) + ": frame is not a unit quaternion");
  }
}

}  // namespace hexable
