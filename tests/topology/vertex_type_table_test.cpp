// VertexTypeTable: loading data/vertex_types/ and classifying links by their canonical code.
#include "core/topology/vertex_type_table.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "core/util/error.h"
#include "core/util/random.h"
#include "tests/support/cli_run.h"
#include "tests/support/random_link.h"

using hexable::VertexLink;
using hexable::VertexTypeTable;
using hexable::test::LinkKind;
using hexable::test::scrambled;

namespace {
const VertexTypeTable& table() {
  static const VertexTypeTable t = VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  return t;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
}  // namespace

TEST(VertexTypeTable, Loads_11_interior_and_237_boundary_types) {
  EXPECT_EQ(table().interior().types.size(), 11u);
  EXPECT_EQ(table().boundary().types.size(), 237u);
  EXPECT_EQ(table().find("B001")->num_hexahedra, 1);
  EXPECT_EQ(table().find("nonsense"), nullptr);
}

TEST(VertexTypeTable, Octahedron_is_the_regular_interior_vertex) {
  const VertexLink oct{6, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {5, 2, 1}, {5, 3, 2}, {5, 4, 3}, {5, 1, 4}}};
  const auto* e = table().classify_entry(oct);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->signature, (std::vector<int>{0, 6, 0}));
  EXPECT_EQ(e->hopf_poincare_eighths, 0);
}

TEST(VertexTypeTable, Every_entry_classifies_as_itself_after_scrambling) {
  hexable::Rng rng(20261214);
  for (const auto* list : {&table().interior(), &table().boundary()})
    for (const auto& e : list->types)
      for (int k = 0; k < 4; ++k) {
        const VertexLink l = scrambled(e.link(), rng);
        EXPECT_EQ(table().classify(l).value_or("none"), e.id) << "seed 20261214, round " << k;
        const auto* by_code = table().classify_by_code(l);
        ASSERT_NE(by_code, nullptr) << e.id;
        EXPECT_EQ(by_code->id, e.id);
        // The mirror image is the type named by mirror_of.
        EXPECT_EQ(table().classify(hexable::mirror_link(l)).value_or("none"), e.mirror_of);
      }
}

TEST(VertexTypeTable, Links_outside_the_bounds_are_not_types) {
  // A disc of 9 triangles: the wheel of 5 triangles with 4 ears (beyond H = 8 only by count).
  VertexLink big{6, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1}}};
  for (int i = 0; i < 4; ++i) {
    const int a = 1 + i, b = 2 + i;
    big.triangles.push_back({b, a, big.num_vertices++});
  }
  EXPECT_FALSE(table().classify(big).has_value());
  // A sphere with a valence-6 vertex: the bipyramid over a hexagon.
  VertexLink bip{8, {}};
  for (int i = 0; i < 6; ++i) {
    bip.triangles.push_back({6, i, (i + 1) % 6});
    bip.triangles.push_back({7, (i + 1) % 6, i});
  }
  EXPECT_FALSE(table().classify(bip).has_value());
  // Garbage.
  EXPECT_FALSE(table().classify(VertexLink{5, {{0, 1, 2}, {0, 3, 4}}}).has_value());
  EXPECT_FALSE(table().classify(VertexLink{}).has_value());
}

RC_GTEST_PROP(VertexTypeTableProperty, Classify_accepts_any_input_and_agrees_with_the_code, ()) {
  const int n = *rc::gen::inRange(0, 12);
  const auto raw = *rc::gen::container<std::vector<int>>(rc::gen::inRange(-1, 12));
  VertexLink l{n, {}};
  for (std::size_t i = 0; i + 2 < raw.size(); i += 3) l.triangles.push_back({raw[i], raw[i + 1], raw[i + 2]});
  RC_ASSERT(table().classify_entry(l) == table().classify_by_code(l));
}

// Random soups are almost never spheres or discs, so the shortcut met only rejections there:
// links built valid (tests/support/random_link.h), scrambled, of 4-12 vertices drawn unsized.
// The shortcut agrees with the code, a table entry found has the link's shape and triangle count,
// and each class (sphere or disc, in the tables or not) is met often enough.
TEST(VertexTypeTableProperty, Shortcut_agrees_with_code_on_constructed_links) {
  int classes[2][2] = {{0, 0}, {0, 0}};  // [disc][in the tables]
  const bool ok = rc::check("classification of constructed spheres and discs", [&] {
    const bool disc = *rc::gen::arbitrary<bool>();
    const int n = *rc::gen::resize(100, rc::gen::inRange(4, 13));
    hexable::Rng rng(*rc::gen::resize(100, rc::gen::arbitrary<std::uint32_t>()));
    const VertexLink l = scrambled(random_link(rng, disc ? LinkKind::disc : LinkKind::sphere, n), rng);
    const auto* e = table().classify_entry(l);
    RC_ASSERT(e == table().classify_by_code(l));
    RC_TAG(disc ? "disc" : "sphere", e ? "in the tables" : "not in the tables");
    if (e) {
      RC_ASSERT(e->boundary.empty() == !disc);
      RC_ASSERT(e->num_hexahedra == static_cast<int>(l.triangles.size()));
    }
    ++classes[disc][e != nullptr];
  });
  EXPECT_TRUE(ok);
  for (int d = 0; d < 2; ++d)
    for (int in = 0; in < 2; ++in) EXPECT_GE(classes[d][in], 8) << (d ? "discs" : "spheres") << (in ? " in" : " not in") << " the tables";
}

TEST(VertexTypeTable, Load_errors_name_the_file) {
  const auto dir = hexable::test::scratch_dir();
  std::filesystem::create_directories(dir);
  const std::string d = dir.string();
  std::filesystem::remove(dir / "interior.json");
  try {
    VertexTypeTable::load(d);
    FAIL() << "loaded a missing table";
  } catch (const hexable::Error& e) {
    EXPECT_NE(std::string(e.what()).find("interior.json"), std::string::npos) << e.what();
  }
  std::ifstream in(HEXABLE_DATA_DIR "/vertex_types/interior.json");
  std::string interior((std::istreambuf_iterator<char>(in)), {});
  std::ifstream inb(HEXABLE_DATA_DIR "/vertex_types/boundary.json");
  std::string boundary((std::istreambuf_iterator<char>(inb)), {});
  write(d + "/boundary.json", boundary);
  // Malformed JSON.
  write(d + "/interior.json", interior.substr(0, 100));
  EXPECT_THROW(VertexTypeTable::load(d), hexable::Error);
  // An entry renamed to duplicate another type's triangles: I02 given I01's triangles.
  std::string dup = interior;
  const auto t1 = dup.find("\"triangles\":"), v1 = dup.find(",\"boundary\"");
  const auto t2 = dup.find("\"triangles\":", v1), v2 = dup.find(",\"boundary\"", t2);
  const std::string tris1 = dup.substr(t1, v1 - t1);
  dup.replace(t2, v2 - t2, tris1);
  write(d + "/interior.json", dup);
  try {
    VertexTypeTable::load(d);
    FAIL() << "loaded a table with a wrong entry";
  } catch (const hexable::Error& e) {
    EXPECT_NE(std::string(e.what()).find("interior.json: type I02"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// Near misses of table types (one triangle removed, or an ear added) are where the valence
// histogram shortcut could go wrong: it must agree with the canonical code.
RC_GTEST_PROP(VertexTypeTableProperty, Shortcut_agrees_with_code_on_near_misses, ()) {
  const auto& types = table().boundary().types;
  const auto& e = types[*rc::gen::inRange<std::size_t>(0, types.size())];
  VertexLink l = e.link();
  if (*rc::gen::arbitrary<bool>() && l.triangles.size() > 1) {
    l.triangles.erase(l.triangles.begin() + *rc::gen::inRange<std::size_t>(0, l.triangles.size()));
  } else {
    const std::size_t k = *rc::gen::inRange<std::size_t>(0, e.boundary.size());
    const int a = e.boundary[k], b = e.boundary[(k + 1) % e.boundary.size()];
    l.triangles.push_back({b, a, l.num_vertices++});
  }
  RC_ASSERT(table().classify_entry(l) == table().classify_by_code(l));
}
