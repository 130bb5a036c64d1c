// The orientation-aware canonical code: invariant under renaming, sensitive to mirroring
// exactly for chiral links.
#include "core/topology/link_code.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <numeric>

#include "core/topology/vertex_type_table.h"

using hexable::LinkRotation;
using hexable::MirrorImages;
using hexable::VertexLink;

namespace {
const hexable::VertexTypeTable& table() {
  static const auto t = hexable::VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  return t;
}
hexable::LinkCode code(const VertexLink& l, MirrorImages m) {
  LinkRotation r;
  EXPECT_TRUE(build_link_rotation(l, r));
  return canonical_link(r, m).code;
}
}  // namespace

RC_GTEST_PROP(LinkCodeProperty, Code_is_invariant_under_renaming, ()) {
  const auto& types = table().boundary().types;
  const auto& e = types[*rc::gen::inRange<std::size_t>(0, types.size())];
  const VertexLink l = e.link();
  std::vector<int> perm(l.num_vertices);
  std::iota(perm.begin(), perm.end(), 0);
  const auto keys = *rc::gen::container<std::vector<int>>(perm.size(), rc::gen::arbitrary<int>());
  std::sort(perm.begin(), perm.end(), [&](int a, int b) { return std::tie(keys[a], a) < std::tie(keys[b], b); });
  VertexLink r{l.num_vertices, {}};
  for (const auto& t : l.triangles) r.triangles.push_back({perm[t[1]], perm[t[2]], perm[t[0]]});
  RC_ASSERT(code(r, MirrorImages::distinct) == code(l, MirrorImages::distinct));
  RC_ASSERT(code(r, MirrorImages::identified) == code(l, MirrorImages::identified));
}

TEST(LinkCode, Mirror_changes_the_code_exactly_for_chiral_types) {
  for (const auto* list : {&table().interior(), &table().boundary()})
    for (const auto& e : list->types) {
      const VertexLink m = hexable::mirror_link(e.link());
      EXPECT_EQ(code(m, MirrorImages::distinct) == code(e.link(), MirrorImages::distinct), e.achiral()) << e.id;
      EXPECT_EQ(code(m, MirrorImages::identified), code(e.link(), MirrorImages::identified)) << e.id;
    }
}

TEST(LinkCode, Canonical_relabelling_is_the_table_form) {
  for (const auto& e : table().boundary().types) {
    LinkRotation r;
    ASSERT_TRUE(build_link_rotation(e.link(), r));
    const auto c = canonical_link(r, MirrorImages::distinct);
    EXPECT_EQ(hexable::relabel_link(e.link(), c.new_label, c.mirrored).triangles, e.triangles) << e.id;
  }
}
