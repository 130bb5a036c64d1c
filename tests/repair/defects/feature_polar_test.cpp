// Feature-feature polar sectors (thesis 7.3.3, 7.4.1 step 2) on a hand-made feature mesh: the
// split 2x2x2 cube with its sides, edges and corners as features (tests/repair/fixtures/
// feature_cube.h). A hex-induced field has no polar sector anywhere; a feature curve turning by
// 45 degrees on the bottom side under a constant field leaves v along the same frame axis twice,
// a polar sector, which the repair opens (after the split that gives the one-triangle sector an
// inner edge) and the driver's step (2) too.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/field/random_field.h"
#include "core/repair/correction_driver.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/repair/defects/feature_polar.h"
#include "tests/repair/fixtures/feature_cube.h"
#include "tests/repair/fixtures/single_step_options.h"

namespace {

using namespace hexable;
using hexable::test::feature_cube;
using hexable::test::vertex_at;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");

struct Vee {
  HexSplit s = feature_cube(2);
  TetMesh& m = s.mesh;
  int v = vertex_at(m, {1, 1, 0});
  OctField f;
  Vee() {
    m.tags.edge[find_edge(m, v, vertex_at(m, {2, 1, 0}))] = 50;
    m.tags.edge[find_edge(m, v, vertex_at(m, {1.5, 1.5, 0}))] = 51;
    // Constant frames turned by 10 degrees about z: both curves are nearest to the x axis.
    const double c = std::cos(M_PI / 36), sn = std::sin(M_PI / 36);
    f = field_from_frames(m, std::vector<Quat>(m.num_tets(), Quat{c, 0, 0, sn}));
  }
};

}  // namespace

TEST(FeaturePolar, AHexInducedFieldHasNoPolarSectors) {
  const HexSplit s = feature_cube(2);
  const OctField f = field_from_frames(s.mesh, s.frames);
  int checked = 0;
  for (int v = 0; v < s.mesh.num_vertices(); ++v) {
    const auto sectors = feature_sectors(s.mesh, f, v);
    checked += !sectors.empty();
    for (const FeatureSector& x : sectors) {
      EXPECT_TRUE(x.aligned) << vert_name(v);
      EXPECT_GE(x.valence, 1) << vert_name(v);
    }
  }
  EXPECT_EQ(checked, 8 + 12);  // the corners and the middles of the cube edges
}

TEST(FeaturePolar, ACurveTurningBy45DegreesMakesAPolarSector) {
  Vee z;
  const auto sectors = feature_sectors(z.m, z.f, z.v);
  ASSERT_EQ(sectors.size(), 2u);
  EXPECT_EQ(feature_polar_sectors(z.m, z.f, z.v), 1);
  int polar_faces = 0;
  for (const FeatureSector& x : sectors)
    if (x.valence == 0) polar_faces = static_cast<int>(x.faces.size());
  EXPECT_EQ(polar_faces, 1);  // one triangle: the repair must split first
  const Meshability r = check_meshability(z.m, z.f, kTable);  // the check counts it at v
  EXPECT_EQ(r.counts.feature_polar_sectors, 1);
  EXPECT_FALSE(r.vertex_ok[z.v]);
}

TEST(FeaturePolar, RepairOpensThePolarSector) {
  Vee z;
  const int tets = z.m.num_tets();
  const RepairOutcome o = repair_feature_polar_sector(z.m, z.f, z.v);
  ASSERT_TRUE(o.repaired) << o.reason;
  validate_mesh_and_field(z.m, z.f);
  EXPECT_GT(z.m.num_tets(), tets);
  EXPECT_EQ(feature_polar_sectors(z.m, z.f, z.v), 0);
  for (const FeatureSector& x : feature_sectors(z.m, z.f, z.v)) EXPECT_GE(x.valence, 1);
  EXPECT_EQ(check_meshability(z.m, z.f, kTable).counts.feature_polar_sectors, 0);
}

TEST(FeaturePolar, RepairReportsWhyAndLeavesTheInputWithoutAPolarSector) {
  Vee z;
  const int corner = vertex_at(z.m, {0, 0, 0});
  const TetMesh m0 = z.m;
  const RepairOutcome o = repair_feature_polar_sector(z.m, z.f, corner);
  EXPECT_FALSE(o.repaired);
  EXPECT_NE(o.reason.find("no feature-feature polar sector"), std::string::npos) << o.reason;
  EXPECT_EQ(z.m.tets, m0.tets);
}

TEST(FeaturePolar, DriverStepTwoOpensIt) {
  Vee z;
  const CorrectionOptions o = test::single_step_options();  // step (2) itself
  const CorrectionReport r = correct_field(z.m, z.f, kTable, o);
  validate_mesh_and_field(z.m, z.f);
  EXPECT_EQ(r.operations[RepairOp::feature_polar], 1);
  // Step (5) may zip the arc made here back into the sector (S1 on the zipper node it leaves at
  // y): the count left is the one recorded right after step (2).
  const auto step2 = std::find_if(r.steps.begin(), r.steps.end(),
                                  [](const StepRecord& s) { return s.step == RepairStep::feature_polar; });
  ASSERT_NE(step2, r.steps.end());
  EXPECT_EQ(step2->repaired, 1);
  EXPECT_EQ(step2->left, 0);
}

// On random fields (perturbed hex-induced, smooth, uniform: the kind drawn by gen::element,
// uniform over the run) over the jittered feature cube, every vertex with a polar sector gets it
// opened (one fewer there, mesh and field valid) or a reason with the input untouched. Floors
// per kind on the cases that had a polar sector, and on the repairs done.
TEST(FeaturePolar, Feature_polar_repair_opens_the_sector_or_says_why) {
  static const HexSplit cube = feature_cube(2, 0.15);
  std::array<int, 3> cases{}, repaired{};
  const bool ok = rc::check("feature polar repair opens the sector or says why", [&] {
    const auto seed = *rc::gen::resize(100, rc::gen::inRange<std::uint64_t>(1, 1u << 30));
    const int kind = *rc::gen::element(0, 1, 2);
    RC_TAG(kind);
    TetMesh m = cube.mesh;
    OctField f = field_from_frames(m, kind == 0   ? perturbed_frames(cube.frames, 1.2, seed)
                                      : kind == 1 ? smooth_random_frames(m, seed)
                                                  : uniform_random_frames(m.num_tets(), seed));
    std::vector<int> polar;
    for (int v = 0; v < m.num_vertices(); ++v)
      if (feature_polar_sectors(m, f, v) > 0) polar.push_back(v);
    if (polar.empty()) return;
    ++cases[kind];
    const int v = *rc::gen::elementOf(polar);
    const int before = feature_polar_sectors(m, f, v);
    const OctField f0 = f;
    const RepairOutcome o = repair_feature_polar_sector(m, f, v);
    if (!o.repaired) {
      RC_TAG("refused");
      RC_ASSERT(!o.reason.empty());
      RC_ASSERT(m.tets == cube.mesh.tets);
      RC_ASSERT(f.matching == f0.matching);
      return;
    }
    RC_TAG("repaired");
    validate_mesh_and_field(m, f);
    RC_ASSERT(feature_polar_sectors(m, f, v) < before);
    ++repaired[kind];
  });
  EXPECT_TRUE(ok);
  std::printf("feature polar: cases with a polar sector %d %d %d, repaired %d %d %d (perturbed, smooth, uniform)\n",
              cases[0], cases[1], cases[2], repaired[0], repaired[1], repaired[2]);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(cases[k], 15) << "kind " << k;
    EXPECT_GE(repaired[k], 8) << "kind " << k;
  }
}
