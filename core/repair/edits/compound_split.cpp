#include "core/repair/edits/compound_split.h"

#include "core/field/edge_type.h"
#include "core/repair/check/meshability.h"
#include "core/repair/edits/triangle_twist.h"

namespace hexable {

RepairOutcome split_edge(const TetMesh& m, OctField& f, int e1) {
  RepairOutcome out;
  if (refuse_edge_out_of_range(m, e1, out)) return out;
  const EdgeDefect d = edge_defect(m, f, e1, edge_type(m, f, e1));
  if (d == EdgeDefect::none || d == EdgeDefect::polar_wedge) {
    out.reason = edge_name(e1) + (d == EdgeDefect::none ? " is meshable" : " has a polar wedge (polar_wedge.h)");
    return out;
  }
  const EdgeFan fan = edge_fan(m, e1);
  const int n = fan.size();
  std::vector<int> faces;
  for (int k = 0; k < (m.edge_boundary[e1] ? n - 1 : n); ++k) faces.push_back(fan.exits[k]);
  return best_triangle_twist(m, f, e1, faces);
}

}  // namespace hexable
