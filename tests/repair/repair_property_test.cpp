// Each repair removes the defect it targets or says why not (thesis 7.3), on random fields over
// a jittered split hex grid: after every call the field is consistent (R_ji = R_ij^-1); a
// reported repair leaves its edge meshable, changes edge types only on the edges it names, and
// never raises the number of non-meshable edges; a refusal leaves the field as it was.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>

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

// The edge is drawn among the defective ones; floors on the repairs done, for polar wedges and
// for compound splits each (both are tagged with the outcome).
TEST(Repairs, Edge_repairs_remove_their_defect_or_leave_the_field_unchanged) {
  std::array<std::array<int, 2>, 2> outcomes{};  // [polar wedge][repaired]
  const bool ok = rc::check("edge repairs remove their defect or leave the field unchanged", [&] {
    const TetMesh& m = grid().mesh;
    const auto seed = *rc::gen::resize(100, rc::gen::inRange<std::uint64_t>(1, 1u << 30));
    OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
    const Meshability before = check_meshability(m, f, {});
    std::vector<int> bad;
    for (int e = 0; e < m.num_edges(); ++e)
      if (before.edge[e] != EdgeDefect::none) bad.push_back(e);
    RC_ASSERT(!bad.empty());  // a uniform random field on 192 tetrahedra always has defects
    // Polar wedges or compound edges, drawn unsized, then one edge of that kind.
    const bool wedges = *rc::gen::arbitrary<bool>();
    std::vector<int> kind;
    for (int e : bad)
      if ((before.edge[e] == EdgeDefect::polar_wedge) == wedges) kind.push_back(e);
    const int e = *rc::gen::elementOf(kind.empty() ? bad : kind);
    const bool wedge = before.edge[e] == EdgeDefect::polar_wedge;
    const OctField start = f;
    const RepairOutcome o = wedge ? repair_polar_wedge(m, f, e) : split_edge(m, f, e);
    validate(m, f);
    RC_TAG(wedge ? "polar wedge" : "compound split", o.repaired);
    const Meshability after = check_meshability(m, f, {});
    if (!o.repaired) {
      RC_ASSERT(!o.reason.empty());
      RC_ASSERT(f.matching == start.matching);
    } else {
      RC_ASSERT(after.edge[e] == EdgeDefect::none);
      RC_ASSERT(after.counts.non_meshable_edges < before.counts.non_meshable_edges);
      for (int x = 0; x < m.num_edges(); ++x) {
        if (std::find(o.changed_edges.begin(), o.changed_edges.end(), x) != o.changed_edges.end()) continue;
        RC_ASSERT(after.graph.types[x].kind == before.graph.types[x].kind);
        RC_ASSERT(after.graph.types[x].index4 == before.graph.types[x].index4);
      }
    }
    ++outcomes[wedge][o.repaired];
  });
  EXPECT_TRUE(ok);
  std::printf("edge repairs: polar wedges %d repaired, %d refused; compound splits %d repaired, %d refused\n",
              outcomes[1][1], outcomes[1][0], outcomes[0][1], outcomes[0][0]);
  EXPECT_GE(outcomes[1][1], 25);
  EXPECT_GE(outcomes[0][1], 25);
}
