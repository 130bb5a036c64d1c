#include "core/merge/verify_graph.h"

#include "core/field/edge_type.h"
#include "core/field/singularity_graph.h"
#include "core/merge/frames.h"

namespace hexable {

GraphCheck verify_graph(const MergeProblem& p, const OctField& f, double tolerance) {
  GraphCheck g;
  const std::vector<EdgeType> types = edge_types(p.mesh, f);
  for (int e = 0; e < p.mesh.num_edges(); ++e) {
    const EdgeType& t = types[e];
    const int want = p.index4[e];
    g.singular_edges += want != 0;
    const bool ok = want == 0 ? t.kind == EdgeKind::regular : t.kind == EdgeKind::admissible && t.index4 == want;
    if (ok) continue;
    if (g.num_mismatches++ < 20)
      g.mismatches.push_back(edge_name(e) + " (" + vert_name(p.mesh.edges[e][0]) + "-" + vert_name(p.mesh.edges[e][1]) +
                             "): prescribed " + quarter_string(want) + ", field " + edge_kind_name(t.kind) +
                             (t.kind == EdgeKind::admissible ? " " + quarter_string(t.index4) : std::string()));
  }
  g.max_alignment_deg = max_alignment_error_deg(p, f.frames);
  g.matches = g.num_mismatches == 0 && g.max_alignment_deg <= tolerance;
  return g;
}

}  // namespace hexable
