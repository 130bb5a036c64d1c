// The report every repair operation returns (thesis 7.3: each repair removes its defect or says
// why it cannot).
#pragma once
#include <string>
#include <vector>

namespace hexable {

struct RepairOutcome {
  bool repaired = false;
  std::string reason;              // when not repaired: why (names the element)
  std::vector<int> changed_edges;  // edges whose type may have changed
};

}  // namespace hexable
