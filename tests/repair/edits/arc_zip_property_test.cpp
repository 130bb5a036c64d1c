// Properties of arc zipping and unzipping (thesis 7.3.1) on plane strips of a split hex grid,
// in a random gauge (every chart turned by a random group element, so that transports and
// the matching update formula are exercised with non-trivial matchings everywhere).
#include "core/repair/edits/arc_zip.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "core/field/edge_type.h"
#include "tests/repair/fixtures/strip_fixture.h"

namespace {

using namespace hexable;
using hexable::test::StripGrid;

// 4 * index of edge e oriented towards +C; 0 for regular edges, 99 for compound ones.
int signed_index(const StripGrid& g, const OctField& f, int e) {
  const TetMesh& m = g.mesh();
  const EdgeType t = edge_type(m, f, e);
  if (t.kind == EdgeKind::compound) return 99;
  const double d = m.points[m.edges[e][1]][g.C] - m.points[m.edges[e][0]][g.C];
  return d > 0 ? t.index4 : -t.index4;
}

bool same_mod4(int a, int b) { return ((a - b) % 4 + 4) % 4 == 0; }

struct Setup {
  StripGrid grid;
  OctField field;
  int p, q, s1, s2;
};

rc::Gen<Setup> gen_setup() {
  return rc::gen::exec([] {
    const int plane = *rc::gen::inRange(0, 3);
    const int strip = (plane + *rc::gen::inRange(1, 3)) % 3;
    const int k = *rc::gen::inRange(1, 4);
    const int p = *rc::gen::inRange(1, 3), q = *rc::gen::inRange(p + 1, 4);
    const int s1 = *rc::gen::element(-1, 1), s2 = *rc::gen::element(-1, 1);
    StripGrid g(plane, strip, k);
    const TetMesh& m = g.mesh();
    std::vector<Oct> gauge;
    for (int id : *rc::gen::container<std::vector<int>>(m.num_tets(), rc::gen::inRange(0, 24)))
      gauge.push_back(Oct::from_id(id));
    OctField f = change_gauge(m, field_from_frames(m, g.split.frames), gauge);
    // A1 on the line s = p, unzipped out of the boundary across [0, p]; A2 on s = q across [q, 4].
    const auto l1 = g.line(p), l2 = g.line(q);
    RC_ASSERT(unzip_arc(m, f, g.strip(0, p), l1[l1.size() / 2], s1).ok);
    RC_ASSERT(unzip_arc(m, f, g.strip(q, 4), l2[l2.size() / 2], s2).ok);
    validate(m, f);
    return Setup{std::move(g), std::move(f), p, q, s1, s2};
  });
}

}  // namespace

RC_GTEST_PROP(ArcZip, Unzipped_lines_are_arcs_of_the_requested_index, ()) {
  const Setup s = *gen_setup();
  for (int e : s.grid.line(s.p)) RC_ASSERT(std::abs(signed_index(s.grid, s.field, e)) == 1);
  const auto l1 = s.grid.line(s.p);
  for (int e : l1) RC_ASSERT(signed_index(s.grid, s.field, e) == signed_index(s.grid, s.field, l1.front()));
}

RC_GTEST_PROP(ArcZip, Zipping_adds_the_indices_and_unzipping_inverts_it, ()) {
  Setup s = *gen_setup();
  const TetMesh& m = s.grid.mesh();
  const auto a1 = s.grid.line(s.p), a2 = s.grid.line(s.q);
  std::vector<int> i1, i2;
  for (int e : a1) i1.push_back(signed_index(s.grid, s.field, e));
  for (int e : a2) i2.push_back(signed_index(s.grid, s.field, e));
  const OctField before = s.field;
  std::vector<EdgeType> types_before = edge_types(m, before);
  const std::vector<int> disk = s.grid.strip(s.p, s.q);
  const TwistOutcome z = zip_arc(m, s.field, disk, a2[a2.size() / 2]);
  RC_ASSERT(z.ok);
  validate(m, s.field);  // R_ji == R_ij^-1 everywhere
  for (int e : a2) RC_ASSERT(edge_type(m, s.field, e).kind == EdgeKind::regular);
  for (std::size_t i = 0; i < a1.size(); ++i) {
    const int after = signed_index(s.grid, s.field, a1[i]);
    RC_ASSERT(same_mod4(after, i1[i] + i2[i]));
    RC_ASSERT((after == 0) == (i1[i] + i2[i] == 0));
  }
  // Outside the disk nothing changes: matchings off D, and the types of edges off dD.
  std::vector<char> on_disk(m.num_half_faces(), 0);
  for (int h : disk) on_disk[h] = on_disk[m.opposite[h]] = 1;
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (!on_disk[h]) RC_ASSERT(s.field.matching[h] == before.matching[h]);
  const std::vector<EdgeType> types_after = edge_types(m, s.field);
  for (int e = 0; e < m.num_edges(); ++e) {
    if (std::binary_search(z.changed_edges.begin(), z.changed_edges.end(), e)) continue;
    RC_ASSERT(types_after[e].kind == types_before[e].kind);
    RC_ASSERT(types_after[e].index4 == types_before[e].index4);
  }
  // Unzipping A2 again with its old index restores the field exactly.
  const int mid = a2[a2.size() / 2];
  const double d = m.points[m.edges[mid][1]][s.grid.C] - m.points[m.edges[mid][0]][s.grid.C];
  RC_ASSERT(unzip_arc(m, s.field, disk, mid, d > 0 ? i2[a2.size() / 2] : -i2[a2.size() / 2]).ok);
  validate(m, s.field);
  RC_ASSERT(s.field.matching == before.matching);
}

TEST(ArcZip, RefusesADiskWithASingularEdgeInside) {
  StripGrid g(1, 0, 2);
  const TetMesh& m = g.mesh();
  OctField f = field_from_frames(m, g.split.frames);
  const auto l = g.line(2);
  ASSERT_TRUE(unzip_arc(m, f, g.strip(0, 2), l[1], 1).ok);
  const OctField before = f;
  const TwistOutcome t = zip_arc(m, f, g.strip(1, 3), g.line(3)[1]);
  EXPECT_FALSE(t.ok);
  EXPECT_NE(t.failure.find("inside the disk"), std::string::npos) << t.failure;
  EXPECT_EQ(f.matching, before.matching);
}

TEST(ArcZip, RefusesAnEdgeOffTheDisk) {
  StripGrid g(1, 0, 2);
  OctField f = field_from_frames(g.mesh(), g.split.frames);
  const TwistOutcome t = zip_arc(g.mesh(), f, g.strip(0, 1), g.line(3)[1]);
  EXPECT_FALSE(t.ok);
  EXPECT_NE(t.failure.find("does not touch"), std::string::npos) << t.failure;
}
