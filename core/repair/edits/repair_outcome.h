// The report every repair operation returns (thesis 7.3: each repair removes its defect or says
// why it cannot).
#pragma once
#include <string>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace hexable {

struct RepairOutcome {
  bool repaired = false;
  std::string reason;              // when not repaired: why (names the element)
  std::vector<int> changed_edges;  // edges whose type may have changed
};

// An edge id outside the mesh is refused with a reason naming it; true when refused.
inline bool refuse_edge_out_of_range(const TetMesh& m, int e, RepairOutcome& out) {
  if (e >= 0 && e < m.num_edges()) return false;
  out.reason = edge_name(e) + " out of range";
  return true;
}

}  // namespace hexable
