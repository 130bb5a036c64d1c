// The field's singularity graph is a property of the field, not of how the mesh is numbered:
// renumbering the tetrahedra and rotating each tetrahedron's vertex list (an even permutation,
// so the orientation is kept) leaves every edge type and every node class unchanged.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>

#include "core/field/random_field.h"
#include "core/field/singularity_graph.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/random.h"

using namespace hexable;

namespace {

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types");

struct Summary {
  std::map<std::array<int, 2>, std::array<int, 3>> edges;  // kind, index4, valence per vertex pair
  std::map<int, std::array<int, 7>> nodes;  // class, plus, minus, other, bnd, type, candidates
  std::size_t arcs = 0;
  bool operator==(const Summary&) const = default;
};

Summary summarise(const TetMesh& m, const OctField& f) {
  const FieldGraph g = field_singularity_graph(m, f, kTable);
  Summary s;
  for (int e = 0; e < m.num_edges(); ++e) {
    const EdgeType& t = g.types[e];
    if (t.kind != EdgeKind::regular)
      s.edges[m.edges[e]] = {static_cast<int>(t.kind), t.index4, t.valence};
  }
  for (const FieldNode& n : g.nodes)
    s.nodes[n.vertex] = {static_cast<int>(n.cls), n.plus, n.minus, n.other, n.boundary_edges, n.type, n.candidates};
  s.arcs = g.arcs.size();
  return s;
}

}  // namespace

// The cases are classes: grid size n = 1, 2, 3 and smooth or uniform random frames, each drawn
// uniformly (gen::element does not scale with rapidcheck's size, gen::inRange does), with a
// floor per class over the run.
TEST(FieldNumbering, Field_graph_is_independent_of_tet_numbering) {
  std::map<std::pair<int, bool>, int> per_class;
  int singular_cases = 0;
  const bool ok = rc::check("the field graph is independent of the tet numbering", [&] {
    const int n = *rc::gen::element(1, 2, 3);
    const std::uint64_t seed = *rc::gen::resize(100, rc::gen::inRange<std::uint64_t>(1, 1u << 30));
    const bool smooth = *rc::gen::element(false, true);
    RC_TAG(n, smooth);
    const HexMesh h = jittered_grid(n, n, n + 1, 0.2, seed);
    const HexSplit s = split_hexes(h.points, h.hexes);
    const auto frames = smooth ? smooth_random_frames(s.mesh, seed) : uniform_random_frames(s.mesh.num_tets(), seed);
    const Summary before = summarise(s.mesh, field_from_frames(s.mesh, frames));

    Rng rng(seed ^ 0xABCDu);
    std::vector<int> order(s.mesh.num_tets());
    std::iota(order.begin(), order.end(), 0);
    for (int i = static_cast<int>(order.size()) - 1; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);
    static constexpr int kEven[3][4] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 3, 1, 0}};
    std::vector<std::array<int, 4>> tets;
    std::vector<Quat> permuted;
    for (int t : order) {
      const auto& r = kEven[rng.below(3)];
      const auto& src = s.mesh.tets[t];
      tets.push_back({src[r[0]], src[r[1]], src[r[2]], src[r[3]]});
      permuted.push_back(frames[t]);
    }
    const TetMesh renumbered = build_tet_mesh(s.mesh.points, tets);
    const Summary after = summarise(renumbered, field_from_frames(renumbered, permuted));
    RC_ASSERT(before.edges == after.edges);
    RC_ASSERT(before.arcs == after.arcs);
    RC_ASSERT(before.nodes == after.nodes);
    ++per_class[{n, smooth}];
    singular_cases += !before.nodes.empty();
  });
  EXPECT_TRUE(ok);
  // Six classes of about 1/6 each: at least 5 of every 100 cases in each; nodes in most.
  int cases = 0;
  for (const auto& [c, k] : per_class) cases += k;
  for (int n = 1; n <= 3; ++n)
    for (const bool smooth : {false, true}) {
      const int k = per_class[std::make_pair(n, smooth)];
      EXPECT_GE(100 * k, 5 * cases) << "n = " << n << (smooth ? " smooth" : " uniform");
    }
  EXPECT_GE(2 * singular_cases, cases);
  std::printf("numbering: %d cases, %d with nodes\n", cases, singular_cases);
}
