// Each repair removes the defect it targets or says why not (thesis 7.3), on random fields over
// a jittered split hex grid: after every call the field is consistent (R_ji = R_ij^-1); a
// reported repair leaves its edge meshable, changes edge types only on the edges it names, and
// never raises the number of non-meshable edges; a refusal leaves the field as it was.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "core/field/random_field.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/edits/compound_split.h"
#include "core/repair/check/meshability.h"
#include "core/repair/defects/polar_wedge.h"

namespace {

using namespace hexable;

const HexSplit& grid() {
  static const HexSplit s = [] {
    const HexMesh h = jittered_grid(2, 2, 2, 0.15, 9);
    return split_hexes(h.points, h.hexes);
  }();
  return s;
}

}  // namespace

RC_GTEST_PROP(Repairs, Edge_repairs_remove_their_defect_or_leave_the_field_unchanged, ()) {
  const TetMesh& m = grid().mesh;
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1u << 30);
  OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
  const Meshability before = check_meshability(m, f, {});
  std::vector<int> bad;
  for (int e = 0; e < m.num_edges(); ++e)
    if (before.edge[e] != EdgeDefect::none) bad.push_back(e);
  RC_PRE(!bad.empty());
  const int e = *rc::gen::elementOf(bad);
  const OctField start = f;
  const RepairOutcome o = before.edge[e] == EdgeDefect::polar_wedge ? repair_polar_wedge(m, f, e) : split_edge(m, f, e);
  validate(m, f);
  const Meshability after = check_meshability(m, f, {});
  if (!o.repaired) {
    RC_ASSERT(!o.reason.empty());
    RC_ASSERT(f.matching == start.matching);
    return;
  }
  RC_ASSERT(after.edge[e] == EdgeDefect::none);
  RC_ASSERT(after.counts.non_meshable_edges < before.counts.non_meshable_edges);
  for (int x = 0; x < m.num_edges(); ++x) {
    if (std::find(o.changed_edges.begin(), o.changed_edges.end(), x) != o.changed_edges.end()) continue;
    RC_ASSERT(after.graph.types[x].kind == before.graph.types[x].kind);
    RC_ASSERT(after.graph.types[x].index4 == before.graph.types[x].index4);
  }
}
