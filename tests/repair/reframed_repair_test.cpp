// The correction with frames recomputed for its matchings (core/repair/reframed_repair.h): the
// field left is the best round's, with its recomputed frames, and `after` is their check.
#include "core/repair/reframed_repair.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/field/random_field.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"

namespace {

using namespace hexable;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");

int defects(const MeshabilityCounts& c) { return c.non_meshable_edges + c.non_meshable_vertices; }

}  // namespace

TEST(ReframedRepair, The_best_round_is_kept_with_its_recomputed_frames_and_its_check_reported) {
  const HexMesh h = structured_grid(2, 2, 2);
  const HexSplit split = split_hexes(h.points, h.hexes);
  int several = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(seed);
    TetMesh m = split.mesh;
    OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
    const ReframedRepair r = correct_field_reframed(m, f, kTable, CorrectionOptions{}, 3);
    validate(m);
    validate(m, f);
    ASSERT_FALSE(r.rounds.empty());
    ASSERT_LE(r.rounds.size(), 3u);
    ASSERT_LT(r.kept_round, static_cast<int>(r.rounds.size()));
    const Meshability now = check_meshability(m, f, kTable);
    EXPECT_EQ(now.counts, r.report.after);
    EXPECT_EQ(now.counts, r.written.counts);
    EXPECT_EQ(r.rounds[r.kept_round], r.report.after);
    for (const MeshabilityCounts& c : r.rounds) EXPECT_LE(defects(r.report.after), defects(c));
    // Only the last round may be clean: a clean check ends the rounds.
    for (std::size_t i = 0; i + 1 < r.rounds.size(); ++i) EXPECT_GT(defects(r.rounds[i]), 0);
    // The frames left are the recomputed ones: recomputing again changes nothing.
    OctField again = f;
    recompute_frames(m, again);
    EXPECT_EQ(check_meshability(m, again, kTable).counts, now.counts);
    several += r.rounds.size() > 1;
  }
  EXPECT_GE(several, 2) << "fields repaired again from recomputed frames";
}
