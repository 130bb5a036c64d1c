#include "core/repair/defects/polar_wedge.h"

#include "core/repair/check/edge_sectors.h"
#include "core/repair/edits/triangle_twist.h"

namespace hexable {

RepairOutcome repair_polar_wedge(const TetMesh& m, OctField& f, int e) {
  RepairOutcome out;
  if (refuse_edge_out_of_range(m, e, out)) return out;
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  std::vector<int> inside;  // the faces strictly inside the wedges
  for (const EdgeSector& s : edge_sectors(m, f, e))
    if (s.aligned && s.valence == 0)
      for (int k = 0; k + 1 < s.count; ++k) inside.push_back(fan.exits[(s.first + k) % n]);
  if (inside.empty()) {
    out.reason = edge_name(e) + ": no polar sector wedge with a triangle inside (a wedge of one tetrahedron needs a split)";
    return out;
  }
  return best_triangle_twist(m, f, e, inside);
}

}  // namespace hexable
