#include "core/util/error.h"
#include "enumerate/triangulations.h"

namespace hexable::enumerate {

ValenceSet::ValenceSet(const std::vector<int>& values) {
  for (int v : values) {
    if (v < 0 || v > kMaxValence) throw Error("valence " + std::to_string(v) + " out of range 0.." + std::to_string(kMaxValence));
    bits |= 1u << v;
  }
}

int ValenceSet::max() const {
  int m = -1;
  for (int v = 0; v <= kMaxValence; ++v)
    if (contains(v)) m = v;
  return m;
}

}  // namespace hexable::enumerate
