// Mesh-changing edits with a field (core/repair/edits/edge_collapse.h), property-tested on a split
// 2x2x2 hex grid with feature tags (tests/repair/fixtures/feature_cube.h) and random fields (hex-induced
// frames perturbed, smooth random, uniform random; core/field/random_field.h): after every split
// and every collapse the mesh, field and features are valid (validate_mesh_and_field), a refused
// collapse leaves them untouched, and the singularity graph away from the operation is unchanged.
// Collapses are drawn from those the conditions allow, so every case of that property collapses.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <string>

#include "core/field/edge_type.h"
#include "core/field/random_field.h"
#include "core/field/singularity_graph.h"
#include "core/repair/edits/edge_collapse.h"
#include "tests/repair/fixtures/feature_cube.h"

namespace {

using namespace hexable;

const HexSplit& cube() {
  static const HexSplit s = test::feature_cube(2, 0.15);
  return s;
}

OctField random_field(const HexSplit& s, int kind, std::uint64_t seed) {
  const TetMesh& m = s.mesh;
  switch (kind) {
    case 0:
      return field_from_frames(m, perturbed_frames(s.frames, 0.6, seed));
    case 1:
      return field_from_frames(m, smooth_random_frames(m, seed));
    default:
      return field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
  }
}

using Pair = std::pair<int, int>;
Pair pair_of(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

std::map<Pair, EdgeType> types_by_pair(const TetMesh& m, const OctField& f) {
  std::map<Pair, EdgeType> out;
  const std::vector<EdgeType> t = edge_types(m, f);
  for (int e = 0; e < m.num_edges(); ++e) out[pair_of(m.edges[e][0], m.edges[e][1])] = t[e];
  return out;
}

// Interior edges: the conjugacy class of the holonomy (admissible or compound, angle).
std::map<Pair, OctClass> classes_by_pair(const TetMesh& m, const OctField& f) {
  std::map<Pair, OctClass> out;
  for (int e = 0; e < m.num_edges(); ++e)
    if (!m.edge_boundary[e]) out[pair_of(m.edges[e][0], m.edges[e][1])] = holonomy(m, f, e).cls();
  return out;
}

// Interior singular nodes by vertex: their class in the field's singularity graph.
std::map<int, NodeClass> interior_nodes(const TetMesh& m, const OctField& f) {
  std::map<int, NodeClass> out;
  for (const FieldNode& n : field_singularity_graph(m, f).nodes)
    if (!n.boundary) out[n.vertex] = n.cls;
  return out;
}

bool same_type(const EdgeType& x, const EdgeType& y) {
  return x.kind == y.kind && x.index4 == y.index4 && x.valence == y.valence && x.boundary == y.boundary;
}

// The collapses the conditions allow on this field (most are refused: features, the link
// condition, two singular merged edges), so that the property below exercises collapses.
std::vector<Collapse> allowed_collapses(const TetMesh& m, const OctField& f) {
  std::vector<Collapse> out;
  for (int e = 0; e < m.num_edges(); ++e)
    for (int a : m.edges[e])
      if (collapse_field_refusal(m, f, {e, a}).empty()) out.push_back({e, a});
  return out;
}

// The field's kind (random_field) drawn uniformly and tagged: gen::inRange scales with
// rapidcheck's size and would draw the uniform random fields only in the last cases.
int draw_kind() {
  const int kind = *rc::gen::element(0, 1, 2);
  RC_TAG(kind);
  return kind;
}

// Runs a property whose body returns the field kind it drew, and floors the cases per kind.
template <typename Body>
void check_per_kind(const std::string& name, Body body) {
  std::array<int, 3> per_kind{};
  EXPECT_TRUE(rc::check(name, [&] { ++per_kind[body()]; }));
  for (int k = 0; k < 3; ++k) EXPECT_GE(per_kind[k], 20) << name << ": field kind " << k;
}

}  // namespace

TEST(EdgeEdits, Edge_split_keeps_a_valid_mesh_and_field) {
  check_per_kind("edge split keeps a valid mesh and field", [&] {
    const int kind = draw_kind();
    const HexSplit& s = cube();
    const auto seed = *rc::gen::resize(100, rc::gen::inRange<std::uint64_t>(1, 1u << 30));
    TetMesh m = s.mesh;
    OctField f = random_field(s, kind, seed);
    const auto before = types_by_pair(m, f);
    const auto nodes_before = interior_nodes(m, f);
    const int e = *rc::gen::resize(100, rc::gen::inRange(0, m.num_edges()));
    const int a = m.edges[e][0], b = m.edges[e][1];
    const RepairOutcome o = split_mesh_edge(m, f, e);
    RC_ASSERT(o.repaired);
    validate_mesh_and_field(m, f);
    const int mid = m.num_vertices() - 1;
    const auto after = types_by_pair(m, f);
    // {a, b} becomes two edges, and each face of its fan gets an edge {mid, c}.
    RC_ASSERT(after.size() == before.size() + 1 + static_cast<std::size_t>(s.mesh.fan_size(e)) +
                                  (s.mesh.edge_boundary[e] ? 1 : 0));
    for (const auto& [p, t] : before) {
      if (p == pair_of(a, b)) {
        RC_ASSERT(same_type(after.at(pair_of(a, mid)), t));
        // {mid, b} is stored from b (ids increase along edges), the reverse of {a, b}; the type of
        // a boundary edge under a field that is not boundary aligned depends on that direction
        // (its edge axis is read in the last chart of the fan), so only interior ones compare.
        if (!t.boundary) RC_ASSERT(same_type(after.at(pair_of(mid, b)), t));
      } else {
        RC_ASSERT(same_type(after.at(p), t));
      }
    }
    for (const auto& [p, t] : after)
      if ((p.first == mid || p.second == mid) && p != pair_of(a, mid) && p != pair_of(mid, b))
        RC_ASSERT(t.kind == EdgeKind::regular);
    // The interior nodes of the singularity graph, with their classes, are those of before (the
    // new vertex lies on the split edge's arc, or on no arc). Splits of boundary edges may change
    // the boundary types at b (see above), so only interior splits compare.
    if (!s.mesh.edge_boundary[e]) RC_ASSERT(interior_nodes(m, f) == nodes_before);
    return kind;
  });
}

// A refused collapse says why and leaves mesh and field untouched.
TEST(EdgeEdits, Refused_collapses_leave_mesh_and_field_untouched) {
  check_per_kind("refused collapses leave mesh and field untouched", [&] {
    const int kind = draw_kind();
    const HexSplit& s = cube();
    TetMesh m = s.mesh;
    OctField f = random_field(s, kind, *rc::gen::resize(100, rc::gen::inRange<std::uint64_t>(1, 1u << 30)));
    const int e = *rc::gen::resize(100, rc::gen::inRange(0, m.num_edges()));
    const int a = m.edges[e][*rc::gen::element(0, 1)];
    const std::string why = collapse_field_refusal(m, f, {e, a});
    const OctField f0 = f;
    const RepairOutcome o = collapse_mesh_edge(m, f, {e, a});
    RC_ASSERT(o.repaired == why.empty());
    if (o.repaired) return kind;
    RC_ASSERT(o.reason == why);
    RC_ASSERT(m.tets == s.mesh.tets);
    RC_ASSERT(f.matching == f0.matching);
    return kind;
  });
}

// Every case is a collapse the conditions allow (drawn from allowed_collapses), so each of the
// runs checks the invariants after an applied collapse.
TEST(EdgeEdits, Edge_collapse_keeps_a_valid_mesh_and_field) {
  check_per_kind("edge collapse keeps a valid mesh and field", [&] {
    const int kind = draw_kind();
    const HexSplit& s = cube();
    const auto seed = *rc::gen::resize(100, rc::gen::inRange<std::uint64_t>(1, 1u << 30));
    TetMesh m = s.mesh;
    OctField f = random_field(s, kind, seed);
    const std::vector<Collapse> allowed = allowed_collapses(m, f);
    RC_ASSERT(!allowed.empty());  // the feature cube always has interior edges that collapse
    const Collapse c = *rc::gen::elementOf(allowed);
    const int e = c.edge, a = c.remove, b = m.edges[e][0] == a ? m.edges[e][1] : m.edges[e][0];
    const auto before = types_by_pair(m, f);
    const auto before_class = classes_by_pair(m, f);
    std::vector<char> near(m.num_vertices(), 0);  // the vertices of the star of a
    for (int t : vertex_tets(m, a))
      for (int x : m.tets[t]) near[x] = 1;
    const RepairOutcome o = collapse_mesh_edge(m, f, c);
    RC_ASSERT(o.repaired);
    validate_mesh_and_field(m, f);
    const auto after = types_by_pair(m, f);
    const auto after_class = classes_by_pair(m, f);
    for (const auto& [p, t] : before) {
      if (p == pair_of(a, b)) continue;
      const Pair q = pair_of(p.first == a ? b : p.first, p.second == a ? b : p.second);
      const EdgeType& u = after.at(q);
      const int other_end = p.first == b ? p.second : p.second == b ? p.first : -1;
      if (other_end >= 0 && before.count(pair_of(a, other_end))) continue;  // {b, c} merged: checked from {a, c}
      if (q != p && before.count(q)) {
        // Merged edges {a, c} and {b, c}: the holonomy class of the singular one of the two.
        if (!t.boundary && !before.at(q).boundary && !u.boundary) {
          const OctClass k = before_class.at(p) != OctClass::identity ? before_class.at(p) : before_class.at(q);
          RC_ASSERT(after_class.at(q) == k);
        }
        continue;
      }
      if (!near[p.first] && !near[p.second]) {
        RC_ASSERT(same_type(u, t));  // away from the operation: untouched
      } else if (!t.boundary) {
        // In the star of a the holonomy class is kept (the valence, read from dihedral angles,
        // may change with the moved vertex, and with it the index of a regular holonomy).
        RC_ASSERT(after_class.at(q) == before_class.at(p));
      }
    }
    return kind;
  });
}
