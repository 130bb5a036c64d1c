// The search's hints (core/merge/solver/merge_hint.h, geometric_hint.h): matchings related up to gauge;
// a search that takes a solution as its hint returns that solution up to gauge (this checks the
// search's "without loss of generality" steps: were a gauge choice (free charts, decidable
// patches, representatives of double cosets) to exclude the hint's solution, no candidate at a
// later branch would agree with the hint and the result would differ from it); the geometric
// hint on a box.
#include "core/merge/solver/merge_hint.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

#include "core/field/field_io.h"
#include "core/merge/problem/chart_forest.h"
#include "core/merge/solver/chart_merging.h"
#include "core/merge/inputs/from_field.h"
#include "core/merge/inputs/from_hex.h"
#include "core/merge/solver/geometric_hint.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/util/error.h"
#include "core/util/random.h"
#include "tests/support/random_merge_input.h"

namespace hexable {
namespace {

// A random gauge in each tetrahedron's alignment stabilizer (5.1.2) applied to matchings.
std::vector<Oct> regauge(const MergeProblem& p, const std::vector<Oct>& a, Rng& rng) {
  const TetMesh& m = p.mesh;
  std::vector<Oct> g(m.num_tets());
  for (int t = 0; t < m.num_tets(); ++t) {
    std::vector<int> ids;
    for (int id = 0; id < Oct::order; ++id)
      if ((stabilizer_of_dirs(aligned_dirs(p, t)) >> id) & 1u) ids.push_back(id);
    g[t] = Oct::from_id(ids[rng.below(ids.size())]);
  }
  std::vector<Oct> b = a;
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] >= 0) b[h] = g[m.opposite[h] / 4] * a[h] * g[h / 4].inverse();
  return b;
}

TEST(MergeHint, Gauge_equivalence_holds_under_regauging_and_sees_one_changed_matching) {
  const HexMergeInput in = merge_problem_from_hex(hex_edge_fan(5, 2));
  const MergeProblem& p = in.problem;
  const TetMesh& m = p.mesh;
  Rng rng(11);
  const std::vector<Oct> b = regauge(p, in.reference, rng);
  EXPECT_NE(b, in.reference);
  EXPECT_TRUE(gauge_equivalent(p, in.reference, b));
  EXPECT_TRUE(gauge_equivalent(p, b, in.reference));
  // Changing one interior face changes the holonomy of its interior edges' fans (gauge invariant
  // up to conjugation), so no gauge relates the result to the reference.
  int changed = 0;
  for (int h = 0; h < m.num_half_faces() && changed < 40; h += 7) {
    if (m.opposite[h] < 0 || (face_allowed(p, h) & oct_bit(Oct::rot(0, 1) * b[h])) == 0) continue;
    std::vector<Oct> c = b;
    c[h] = Oct::rot(0, 1) * b[h];
    c[m.opposite[h]] = c[h].inverse();
    EXPECT_FALSE(gauge_equivalent(p, in.reference, c)) << half_face_name(h);
    std::vector<int> given(c.size());
    for (std::size_t x = 0; x < c.size(); ++x) given[x] = c[x].id();
    EXPECT_GT(relate_up_to_gauge(p, h / 4, given, in.reference).disagreements, 0) << half_face_name(h);
    ++changed;
  }
  EXPECT_GE(changed, 20);
}

// The relation's count is what its gauges miss: on regauged references with a few matchings (and
// their opposites) changed, from a random start, `disagreements` equals the tetrahedra outside
// their stabilizer plus the directed faces where a_h != g_j b_h g_i^-1, counted directly from the
// returned gauges; no change gives none; no other gauge at the start misses fewer.
TEST(MergeHint, Relation_counts_what_its_gauges_miss) {
  int relations = 0, with_misses = 0, choices = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const std::optional<HexMergeInput> in = test::random_hex_merge_input(seed);
    if (!in) continue;
    const MergeProblem& p = in->problem;
    const TetMesh& m = p.mesh;
    Rng rng(seed);
    for (int changes = 0; changes <= 3; ++changes) {
      std::vector<Oct> a = regauge(p, in->reference, rng);
      for (int k = 0; k < changes; ++k) {
        const int h = rng.below(m.num_half_faces());
        if (m.opposite[h] < 0) continue;
        a[h] = Oct::rot(0, 1) * a[h];
        a[m.opposite[h]] = a[h].inverse();
      }
      std::vector<int> given(a.size());
      for (std::size_t h = 0; h < a.size(); ++h) given[h] = a[h].id();
      const int start = rng.below(m.num_tets());
      const GaugeRelation r = relate_up_to_gauge(p, start, given, in->reference);
      std::vector<int> at(m.num_tets(), -1);
      for (std::size_t k = 0; k < r.tets.size(); ++k) at[r.tets[k]] = static_cast<int>(k);
      const auto misses = [&](const std::vector<Oct>& g) {
        int n = 0;
        for (std::size_t k = 1; k < r.tets.size(); ++k)
          n += !((stabilizer_of_dirs(aligned_dirs(p, r.tets[k])) >> g[k].id()) & 1u);
        for (int t : r.tets)
          for (int f = 0; f < 4; ++f) {
            const int h = half_face(t, f), o = m.opposite[h];
            if (o >= 0) n += g[at[o / 4]] * in->reference[h] * g[at[t]].inverse() != a[h];
          }
        return n;
      };
      ASSERT_EQ(r.gauge.size(), r.tets.size());
      EXPECT_EQ(r.disagreements, misses(r.gauge)) << "seed " << seed << ", " << changes << " changes";
      // And it is the best choice at the start: the gauges of each choice g, carried directly along
      // the same breadth-first tree (tetrahedra in r.tets order, faces 0-3), miss no fewer, and the
      // first choice in id order with the fewest gives r.gauge.
      int fewest = -1;
      std::vector<Oct> first_best;
      for (int id = 0; id < Oct::order; ++id) {
        if (!((stabilizer_of_dirs(aligned_dirs(p, start)) >> id) & 1u)) continue;
        std::vector<Oct> g(r.tets.size());
        std::vector<char> reached(m.num_tets(), 0);
        g[0] = Oct::from_id(id);
        reached[start] = 1;
        for (std::size_t k = 0; k < r.tets.size(); ++k)
          for (int f = 0; f < 4; ++f) {
            const int h = 4 * r.tets[k] + f, o = m.opposite[h];
            if (o < 0 || reached[o / 4]) continue;
            reached[o / 4] = 1;
            g[at[o / 4]] = a[h] * g[k] * in->reference[h].inverse();
          }
        if (const int n = misses(g); fewest < 0 || n < fewest) {
          fewest = n;
          first_best = g;
        }
        ++choices;
      }
      EXPECT_EQ(r.disagreements, fewest) << "seed " << seed << ", " << changes << " changes";
      EXPECT_EQ(r.gauge, first_best) << "seed " << seed << ", " << changes << " changes";
      if (changes == 0) {
        EXPECT_EQ(r.disagreements, 0) << "seed " << seed;
      }
      ++relations;
      with_misses += r.disagreements > 0;
    }
  }
  EXPECT_GE(relations, 44);    // measured 48
  EXPECT_GE(with_misses, 25);  // measured 34
  EXPECT_GE(choices, 200);     // start gauges compared: measured 272
}

// Seeds 1..120 of the random hex inputs and two repaired HexMe fields; floors on the inputs merged
// and on those where the search branches (where the hint has something to decide).
TEST(MergeHint, Search_hinted_by_a_solution_returns_it_up_to_gauge) {
  std::vector<std::pair<std::string, FieldMergeInput>> fields;
  for (const char* name : {"s02c_prism", "s06b_dodecahedron"}) {
    const FieldFile file = read_field(std::string(HEXABLE_DATA_DIR) + "/fields/" + name + "_repaired.vtk");
    fields.push_back({name, merge_problem_from_field(file.mesh, file.field(name), name)});
  }
  int inputs = 0, branched = 0, differs_unhinted = 0, geometric = 0;
  const auto check = [&](const MergeProblem& p, const std::vector<Oct>& reference, const std::string& name) {
    MergeOptions o;
    o.hint = &reference;
    const MergeResult r = determine_matchings(p, o);
    ASSERT_EQ(r.status, MergeStatus::feasible) << name;
    EXPECT_TRUE(check_matchings(p, r.matching).empty()) << name;
    EXPECT_TRUE(gauge_equivalent(p, r.matching, reference)) << name;
    EXPECT_EQ(r.backtracks, 0) << name;  // the hinted candidate never fails: it extends to the hint
    MergeOptions faces;
    faces.patch_search = false;  // the geometric order is the search over faces'
    const MergeResult plain = determine_matchings(p, faces);
    ASSERT_EQ(plain.status, MergeStatus::feasible) << name;
    EXPECT_TRUE(check_matchings(p, plain.matching).empty()) << name;  // with the geometric order too
    ++inputs;
    branched += plain.branches > 0;
    differs_unhinted += !gauge_equivalent(p, plain.matching, reference);
    geometric += plain.geometric_hint;
  };
  for (const auto& [name, f] : fields) check(f.problem, f.reference, name);
  for (std::uint64_t seed = 1; seed <= 120; ++seed)
    if (const auto in = test::random_hex_merge_input(seed)) check(in->problem, in->reference, "seed " + std::to_string(seed));
  std::printf(
      "hinted merges: %d inputs; without the hint %d branch, %d end gauge-inequivalent to the source, %d use the "
      "geometric order\n",
      inputs, branched, differs_unhinted, geometric);
  // 80 seeds since the star zippering (merging.md): fewer of them branch at boundary fans; 120
  // since a probe that completes the matchings ends the search (measured: 122 inputs, 50 branch,
  // 37 differ, 2 use the geometric order, where 80 seeds had 1).
  EXPECT_GE(inputs, 60);
  EXPECT_GE(branched, 10);
  EXPECT_GE(differs_unhinted, 6);  // where the hint decides what the search alone would not
  EXPECT_GE(geometric, 2);  // the geometric order at boundary fans really ordered some of them
}

TEST(MergeHint, A_hint_of_the_wrong_size_is_an_error) {
  const HexMergeInput in = merge_problem_from_hex(hex_edge_fan(3, 1));
  const std::vector<Oct> wrong(7);
  MergeOptions o;
  o.hint = &wrong;
  EXPECT_THROW(determine_matchings(in.problem, o), Error);
}

}  // namespace
}  // namespace hexable

namespace hexable {
namespace {

// A box: the smooth field aligned to its boundary is the constant field of the hexahedra, so the
// geometric hint is the hex reference up to gauge (gauges and axes of 5.1.2 taken the same way).
TEST(GeometricHint, Is_the_reference_up_to_gauge_on_a_grid) {
  const HexMergeInput in = merge_problem_from_hex(structured_grid(2, 2, 1));
  const std::vector<Oct> hint = geometric_hint(in.problem);
  ASSERT_EQ(static_cast<int>(hint.size()), in.problem.mesh.num_half_faces());
  EXPECT_TRUE(gauge_equivalent(in.problem, hint, in.reference));
  EXPECT_TRUE(check_matchings(in.problem, hint).empty());
}

// Every face of a tetrahedron with a boundary face contains a boundary edge; a tetrahedron away
// from the boundary (no boundary vertex) has none.
TEST(GeometricHint, Boundary_fans_are_the_faces_with_a_boundary_edge) {
  const HexMergeInput in = merge_problem_from_hex(structured_grid(3, 3, 3));
  const TetMesh& m = in.problem.mesh;
  int boundary_tets = 0, deep_tets = 0;
  for (int t = 0; t < m.num_tets(); ++t) {
    bool touches = false;
    for (int v : m.tets[t]) touches = touches || m.vertex_boundary[v];
    for (int i = 0; i < 4; ++i) {
      if (in.problem.tet_boundary[t] >= 0) {
        EXPECT_TRUE(on_boundary_fan(m, half_face(t, i))) << tet_name(t);
      }
      if (!touches) {
        EXPECT_FALSE(on_boundary_fan(m, half_face(t, i))) << tet_name(t);
      }
    }
    boundary_tets += in.problem.tet_boundary[t] >= 0;
    deep_tets += !touches;
  }
  EXPECT_GT(boundary_tets, 0);
  EXPECT_GT(deep_tets, 0);
}

}  // namespace
}  // namespace hexable
