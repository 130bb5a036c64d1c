// recompute_frames (core/field/frames/field_frames.h): given the matchings of a hex-induced field in
// arbitrary charts (a random gauge) and frames that no longer derive them (perturbed by up to
// 40 degrees, so that closest() misses many faces, but each boundary normal keeps its axis),
// the recomputed frames derive every matching again, the matchings are untouched and the edge
// types (kind, index, valence: the field's topology) are those of the hex mesh.
#include "core/field/frames/field_frames.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/field/edge_type.h"
#include "core/field/frames/frame_report.h"
#include "core/field/random_field.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/random.h"

using namespace hexable;

TEST(FieldFrames, RecomputedFramesDeriveTheMatchingsOfHexInducedFields) {
  struct Shape {
    const char* name;
    HexMesh cells;
  };
  const Shape shapes[] = {{"fan 3", hex_edge_fan(3, 2)}, {"fan 5", hex_edge_fan(5, 2)},
                          {"grid", jittered_grid(3, 2, 2, 0.2, 7)}};
  int singular = 0, missed = 0;
  for (const Shape& sh : shapes)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(std::string(sh.name) + ", seed " + std::to_string(seed));
      const PerturbedHexField p = perturbed_hex_field(sh.cells, 40 * M_PI / 180, seed);
      const TetMesh& m = p.mesh;
      const OctField& exact = p.exact;
      OctField f = p.field;
      const std::vector<Oct> matching = f.matching;
      const int before = frame_disagreements(m, f);
      missed += before > 0;
      recompute_frames(m, f);
      const FrameAgreement a = frame_agreement(m, f);
      EXPECT_EQ(a.disagreeing_faces.size(), 0u);
      EXPECT_EQ(a.full_twist_edges.size(), 0u);
      EXPECT_EQ(frame_disagreements(m, f), 0);
      EXPECT_EQ(f.matching, matching);
      const std::vector<EdgeType> t0 = edge_types(m, exact), t1 = edge_types(m, f);
      for (int e = 0; e < m.num_edges(); ++e) {
        EXPECT_EQ(t1[e].kind, t0[e].kind) << edge_name(e);
        EXPECT_EQ(t1[e].index4, t0[e].index4) << edge_name(e);
        EXPECT_EQ(t1[e].valence, t0[e].valence) << edge_name(e);
        singular += t0[e].index4 != 0;
      }
    }
  EXPECT_GE(missed, 8);      // the perturbed frames did miss matchings in (nearly) every case
  EXPECT_GE(singular, 100);  // and the fields have singular edges whose index must come back
}
