#include "core/field/star_charts.h"

#include <algorithm>

#include "core/util/error.h"

namespace hexable {

int StarCharts::index(int t) const {
  const auto it = std::lower_bound(tets.begin(), tets.end(), t);
  if (it == tets.end() || *it != t) throw Error(tet_name(t) + " is not in the vertex star");
  return static_cast<int>(it - tets.begin());
}

}  // namespace hexable
