#include "core/merge/verify_graph.h"

#include "core/field/edge_type.h"
#include "core/field/field_io.h"
#include "core/field/singularity_graph.h"
#include "core/io/vtk_legacy.h"
#include "core/merge/frames/frames.h"
#include "core/util/error.h"

#include <sstream>

namespace hexable {

std::string mismatch_text(const MergeProblem& p, const GraphMismatch& g) {
  const int e = g.edge;
  return edge_name(e) + " (" + vert_name(p.mesh.edges[e][0]) + "-" + vert_name(p.mesh.edges[e][1]) + "): prescribed " +
         quarter_string(g.prescribed4) + ", field " + edge_kind_name(g.field) +
         (g.field == EdgeKind::admissible ? " " + quarter_string(g.field4) : std::string());
}

std::string first_mismatch(const MergeProblem& p, const GraphCheck& g) {
  return g.mismatches.empty() ? std::string() : mismatch_text(p, g.mismatches[0]);
}

GraphCheck verify_graph(const MergeProblem& p, const OctField& f, double tolerance) {
  GraphCheck g;
  const std::vector<EdgeType> types = edge_types(p.mesh, f);
  for (int e = 0; e < p.mesh.num_edges(); ++e) {
    const EdgeType& t = types[e];
    const int want = p.index4[e];
    g.singular_edges += want != 0;
    const bool ok = want == 0 ? t.kind == EdgeKind::regular : t.kind == EdgeKind::admissible && t.index4 == want;
    if (ok) continue;
    if (g.num_mismatches++ < 20) g.mismatches.push_back({e, want, t.kind, t.index4});
  }
  g.max_alignment_deg = max_alignment_error_deg(p, f.frames);
  g.matches = g.num_mismatches == 0 && g.max_alignment_deg <= tolerance;
  return g;
}

GraphCheck verify_written_field(const MergeProblem& p, const std::string& text, const std::string& file,
                                double tolerance) {
  std::istringstream in(text);
  return verify_read_field(p, field_from_vtk(io::read_vtk_legacy(in, file), file), file, tolerance);
}

GraphCheck verify_read_field(const MergeProblem& p, const FieldFile& f, const std::string& file, double tolerance) {
  if (f.mesh.tets != p.mesh.tets || f.mesh.num_vertices() != p.mesh.num_vertices() || f.matching.empty())
    throw Error(file + ": the mesh and matchings read back are not the " + std::to_string(p.mesh.num_tets()) +
                " tetrahedra written (" + std::to_string(f.mesh.num_tets()) + " tetrahedra, " +
                std::to_string(f.matching.size()) + " matchings)");
  return verify_graph(p, f.field(file), tolerance);
}

}  // namespace hexable
