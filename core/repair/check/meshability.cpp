#include "core/repair/check/meshability.h"

#include "core/mesh/feature_tags.h"
#include "core/repair/check/edge_sectors.h"
#include "core/repair/check/feature_sectors.h"

namespace hexable {

const char* edge_defect_name(EdgeDefect d) {
  switch (d) {
    case EdgeDefect::none: return "none";
    case EdgeDefect::compound: return "compound";
    case EdgeDefect::low_valence: return "low_valence";
    case EdgeDefect::polar_wedge: return "polar_wedge";
    case EdgeDefect::unaligned_sector: return "unaligned_sector";
  }
  return "?";
}

EdgeDefect edge_defect(const TetMesh& m, const OctField& f, int e, const EdgeType& t) {
  if (t.kind == EdgeKind::compound) return EdgeDefect::compound;
  if (!t.boundary && t.kind == EdgeKind::admissible && t.valence < 3) return EdgeDefect::low_valence;
  for (const EdgeSector& s : edge_sectors(m, f, e)) {
    if (!s.aligned) return EdgeDefect::unaligned_sector;
    if (s.valence == 0) return EdgeDefect::polar_wedge;
  }
  return EdgeDefect::none;
}

Meshability check_meshability(const TetMesh& m, const OctField& f, const SignatureTable& table) {
  Meshability r;
  r.graph = field_singularity_graph(m, f, table);
  const int ne = m.num_edges();
  r.edge.assign(ne, EdgeDefect::none);
#pragma omp parallel for schedule(static)
  for (int e = 0; e < ne; ++e) r.edge[e] = edge_defect(m, f, e, r.graph.types[e]);
  r.vertex_ok.assign(m.num_vertices(), 1);
  for (int e = 0; e < ne; ++e) {
    if (r.edge[e] == EdgeDefect::none) continue;
    ++r.counts.non_meshable_edges;
    r.counts.compound_edges += r.edge[e] == EdgeDefect::compound;
    r.counts.polar_wedges += r.edge[e] == EdgeDefect::polar_wedge;
    r.vertex_ok[m.edges[e][0]] = r.vertex_ok[m.edges[e][1]] = 0;
  }
  for (const FieldNode& n : r.graph.nodes) {
    if (n.cls != NodeClass::valid) r.vertex_ok[n.vertex] = 0;
    r.counts.zipper_nodes += n.cls == NodeClass::zipper;
  }
  // Feature-feature polar sectors (7.3.3): two feature curves leaving v along one frame axis.
  std::vector<int> on_curve;
  const std::vector<char> mark = feature_curve_vertices(m);
  for (int v = 0; v < m.num_vertices(); ++v)
    if (mark[v]) on_curve.push_back(v);
  std::vector<int> polar(on_curve.size(), 0);
  const int nc = static_cast<int>(on_curve.size());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nc; ++k) polar[k] = feature_polar_sectors(m, f, on_curve[k]);
  for (int k = 0; k < nc; ++k) {
    r.counts.feature_polar_sectors += polar[k];
    if (polar[k]) r.vertex_ok[on_curve[k]] = 0;
  }
  for (char ok : r.vertex_ok) r.counts.non_meshable_vertices += !ok;
  r.hopf_poincare = field_hopf_poincare(r.graph);
  return r;
}

}  // namespace hexable
