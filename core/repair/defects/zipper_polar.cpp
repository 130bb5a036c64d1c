#include "core/repair/defects/zipper_polar.h"

#include <map>

#include "core/repair/check/local_check.h"
#include "core/repair/defects/vertex_triangle_unzip.h"

namespace hexable {

RepairOutcome open_zipper_sector(const TetMesh& m, OctField& f, int p, const SignatureTable& table) {
  // Non-zipper defects of p's neighbours before any twist: the twist may add only zipper nodes.
  std::map<int, int> other_before;
  for (int t : vertex_tets(m, p))
    for (int w : m.tets[t])
      if (w != p && !other_before.count(w)) other_before[w] = local_counts(m, f, {w}, table).other();
  RepairOutcome out = unzip_triangle_at(m, f, p, [&](int x, int y) {
    return local_non_meshable_vertices(m, f, {p}, table) == 0 &&
           local_counts(m, f, {x, y}, table).other() <= other_before.at(x) + other_before.at(y);
  });
  if (!out.repaired) out.reason += " (S3 needs the node meshable and only zipper nodes beside it)";
  return out;
}

}  // namespace hexable
