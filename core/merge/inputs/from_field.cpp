#include "core/merge/inputs/from_field.h"

#include "core/field/edge_type.h"
#include "core/field/singularity_graph.h"
#include "core/merge/inputs/field_graph_input.h"
#include "core/merge/inputs/from_hex.h"
#include "core/merge/inputs/mesh_split.h"
#include "core/util/error.h"
#include "core/util/rotation.h"

namespace hexable {

namespace {

// The field on the split mesh: each piece keeps the frame of its tetrahedron; a face between
// pieces of one tetrahedron has the identity, a face on an old face that face's matching.
OctField carry_field(const TetMesh& m0, const OctField& f0, const TetMesh& m, const std::vector<int>& parent) {
  OctField f;
  f.frames.resize(m.num_tets());
  f.matching.assign(m.num_half_faces(), Oct::identity());
  for (int t = 0; t < m.num_tets(); ++t) f.frames[t] = f0.frames[parent[t]];
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < 0) continue;
    const int a = parent[h / 4], b = parent[o / 4];
    if (a == b) continue;
    for (int i = 0; i < 4; ++i)
      if (m0.opposite[half_face(a, i)] >= 0 && m0.opposite[half_face(a, i)] / 4 == b) f.matching[h] = f0.matching[half_face(a, i)];
  }
  return f;
}

}  // namespace

FieldMergeInput merge_problem_from_field(const TetMesh& m0, const OctField& f0, const std::string& where) {
  FieldMergeInput in;
  std::vector<int> index4;
  try {
    index4 = field_edge_indices(m0, f0);
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  SplitResult sr = split_for_merging({m0, std::move(index4)});
  in.splits = sr.splits;
  in.tet_parent = std::move(sr.tet_parent);
  MergeProblem& p = in.problem;
  p.mesh = std::move(sr.mesh);
  p.index4 = std::move(sr.index4);
  assign_alignment(p);
  const TetMesh& m = p.mesh;
  const OctField f = carry_field(m0, f0, m, in.tet_parent);
  const std::vector<EdgeType> types = edge_types(m, f);

  // The field's axis of each tetrahedron's singular edge, a -> b, in its chart: the edge type's
  // axis transported along the fan by the matchings (exact; no geometry).
  std::vector<Dir> edge_dir(m.num_tets(), kEdgeAxis);
  for (int e = 0; e < m.num_edges(); ++e) {
    if (p.index4[e] == 0) continue;
    const EdgeType& t = types[e];
    // rot(d, q) = rot(-d, -q): the sign of an index is the frames' vote on the axis direction
    // (edge_type.h), which a split piece of an edge may cast the other way; the holonomy decides.
    if (t.kind != EdgeKind::admissible || (t.index4 != p.index4[e] && t.index4 != -p.index4[e]))
      throw Error(where + ": " + edge_name(e) + " of the split mesh has index " + quarter_string(t.index4) + ", not " +
                  quarter_string(p.index4[e]));
    const EdgeFan fan = edge_fan(m, e);
    const int n = fan.size();
    int k0 = 0;
    while (fan.tets[k0] != t.axis_tet) ++k0;
    std::vector<Dir> d(n);
    d[k0] = t.index4 == p.index4[e] ? t.axis : make_dir(dir_axis(t.axis), -dir_sign(t.axis));
    for (int k = k0; k + 1 < n; ++k) d[k + 1] = f.matching[fan.exits[k]].apply(d[k]);
    for (int k = k0; k > 0; --k) d[k - 1] = f.matching[fan.exits[k - 1]].inverse().apply(d[k]);
    for (int k = 0; k < n; ++k)
      if (p.tet_edge[fan.tets[k]] == e) edge_dir[fan.tets[k]] = d[k];
  }
  // Gauge of 5.1.2: the edge axis to +u, the boundary normal's nearest axis to +v.
  std::vector<Oct> gauge(m.num_tets());
  for (int t = 0; t < m.num_tets(); ++t) {
    const int face = p.tet_boundary[t];
    const Dir normal = face >= 0 ? closest_dir(rotate_inverse(f.frames[t], m.half_face_normal(face))) : kNormalAxis;
    try {
      gauge[t] = alignment_gauge(p, t, edge_dir[t], normal);
    } catch (const Error& e) {
      throw Error(where + ": in " + tet_name(in.tet_parent[t]) + " of the field's mesh, " + e.what());
    }
  }
  in.reference = change_gauge(m, f, gauge).matching;
  for (int v = 0; v < m.num_vertices(); ++v) add_node_constraints(p, v, in.reference);
  validate(p);
  const std::vector<Violation> unmet = check_matchings(p, in.reference);
  if (!unmet.empty())
    throw Error(where + ": the field does not satisfy the constraints read off it (" + std::to_string(unmet.size()) +
                ", first " + first_violation(p, unmet) + ")");
  return in;
}

}  // namespace hexable
