// Properties of the hex-mesh topology over seeded random meshes (grids, pillowings, tet splits
// and compositions; core/cgal/random_hex_mesh.h). Each case logs its seed and recipe.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "core/cgal/random_hex_mesh.h"
#include "core/mesh/hex_analysis.h"
#include "core/mesh/hex_mesh_io.h"
#include "core/mesh/vertex_type_bounds.h"

namespace {

hexable::RandomHexMesh draw() {
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  hexable::Rng rng(seed);
  auto r = hexable::random_hex_mesh(rng);
  RC_LOG() << "seed " << seed << ": " << r.recipe << "\n";
  return r;
}

RC_GTEST_PROP(HexProperties, Eq23_vanishes_on_every_generated_mesh, ()) {
  const auto r = draw();
  const auto a = hexable::analyze_hex_mesh(r.mesh);
  RC_ASSERT(a.nonmanifold_vertices.empty());
  RC_ASSERT(a.hopf_poincare.total() == hexable::Rational(0));
}

RC_GTEST_PROP(HexProperties, Eq24_equals_the_euler_characteristic_of_each_boundary_component, ()) {
  const auto r = draw();
  const auto a = hexable::analyze_hex_mesh(r.mesh);
  RC_ASSERT(!a.quad_hopf_poincare.empty());
  int quads = 0;
  for (const auto& c : a.quad_hopf_poincare) {
    RC_ASSERT(c.sum == hexable::Rational(c.euler_characteristic));
    quads += c.quads;
  }
  RC_ASSERT(quads == static_cast<int>(a.topo.boundary_quads.size()));
}

RC_GTEST_PROP(HexProperties, Arcs_partition_the_singular_edges_with_one_index_each, ()) {
  const auto r = draw();
  const auto a = hexable::analyze_hex_mesh(r.mesh);
  const auto& t = a.topo;
  std::vector<int> seen(t.num_edges(), 0);
  for (std::size_t i = 0; i < a.graph.arcs.size(); ++i) {
    const auto& arc = a.graph.arcs[i];
    const auto edges = a.graph.edges(arc), vertices = a.graph.vertices(arc);
    RC_ASSERT(vertices.size() == edges.size() + 1);
    if (arc.closed) RC_ASSERT(vertices.front() == vertices.back());
    else RC_ASSERT(a.graph.is_node[vertices.front()] && a.graph.is_node[vertices.back()]);
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const int e = edges[k];
      ++seen[e];
      RC_ASSERT(a.graph.edge_arc[e] == static_cast<int>(i));
      RC_ASSERT(hexable::edge_index4(t, e) == arc.index4);
      RC_ASSERT(static_cast<bool>(t.edge_boundary[e]) == arc.boundary);
      // Consecutive vertices of the arc are the ends of its edges.
      const int u = vertices[k], w = vertices[k + 1];
      RC_ASSERT(std::minmax(u, w) == std::minmax(t.edge_vertices[e][0], t.edge_vertices[e][1]));
    }
  }
  for (int e = 0; e < t.num_edges(); ++e) RC_ASSERT(seen[e] == (hexable::edge_index4(t, e) != 0 ? 1 : 0));
}

const hexable::VertexTypeTable& table() {
  static const auto t = hexable::VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  return t;
}

RC_GTEST_PROP(HexProperties, Every_vertex_within_the_bounds_is_found_in_the_tables, ()) {
  const auto r = draw();
  const auto a = hexable::analyze_hex_mesh(r.mesh, &table());
  const auto& t = a.topo;
  int within = 0;
  for (int v = 0; v < t.num_vertices; ++v) {
    if (!t.vertex_used[v] || a.nonmanifold[v]) continue;
    const bool in = hexable::within_table_bounds(t, v, table());
    within += in;
    RC_ASSERT(in == (a.vertex_type[v] != nullptr));
    if (!in) continue;
    // The type agrees with the vertex: interior types for interior vertices, its hexahedra.
    RC_ASSERT(a.vertex_type[v]->boundary.empty() == !t.vertex_boundary[v]);
    RC_ASSERT(a.vertex_type[v]->num_hexahedra == t.hex_valence(v));
  }
  int counted = 0;
  for (const auto& [id, n] : a.vertex_types->by_type) counted += n;
  RC_ASSERT(counted == within);
  RC_ASSERT(counted + a.vertex_types->outside == t.num_used_vertices());
  RC_TAG(within == t.num_used_vertices() ? "all vertices in the tables" : "some vertices outside");
}

// Reflecting x -> -x and relabelling each hexahedron to stay positively oriented mirrors every
// vertex link: each vertex gets the mirror image of its type (mirror_of in the tables).
RC_GTEST_PROP(HexProperties, The_mirrored_mesh_has_the_mirrored_vertex_types, ()) {
  const auto r = draw();
  hexable::HexMesh mirrored = r.mesh;
  for (auto& p : mirrored.points) p[0] = -p[0];
  for (auto& h : mirrored.hexes) h = {h[1], h[0], h[3], h[2], h[5], h[4], h[7], h[6]};
  const auto a = hexable::analyze_hex_mesh(r.mesh, &table());
  const auto b = hexable::analyze_hex_mesh(mirrored, &table());
  for (int v = 0; v < a.topo.num_vertices; ++v) {
    RC_ASSERT((a.vertex_type[v] == nullptr) == (b.vertex_type[v] == nullptr));
    if (a.vertex_type[v]) RC_ASSERT(b.vertex_type[v]->id == a.vertex_type[v]->mirror_of);
  }
}

// Hexahedra up to the labelling of their corners: the sorted vertex ids and the set of faces.
std::set<std::set<int>> faces_of(const hexable::HexMesh& m) {
  std::set<std::set<int>> out;
  for (std::size_t h = 0; h < m.hexes.size(); ++h)
    for (const auto& f : hexable::hex_local::kFaces) {
      std::set<int> face;
      for (const int c : f) face.insert(m.hexes[h][c]);
      out.insert(face);
    }
  return out;
}

RC_GTEST_PROP(HexProperties, Reading_what_the_writers_wrote_gives_the_same_mesh, ()) {
  const auto r = draw();
  std::istringstream vtk_text(hexable::io::write_vtk_legacy(hexable::hex_mesh_to_vtk(r.mesh)));
  const auto vtk = hexable::hex_mesh_from_vtk(hexable::io::read_vtk_legacy(vtk_text, "w.vtk"), "w.vtk");
  RC_ASSERT(vtk.mesh.points == r.mesh.points);
  RC_ASSERT(vtk.mesh.hexes == r.mesh.hexes);
  RC_ASSERT(vtk.warnings.empty());
  std::istringstream medit_text(hexable::io::write_medit(hexable::hex_mesh_to_medit(r.mesh)));
  const auto medit = hexable::hex_mesh_from_medit(hexable::io::read_medit(medit_text, "w.mesh"), "w.mesh");
  RC_ASSERT(medit.mesh.points == r.mesh.points);
  RC_ASSERT(medit.mesh.hexes == r.mesh.hexes);
  // OVM stores cells as faces: the same cells come back, possibly with their corners relabelled
  // by a rotation of the cube; the topology is then the same.
  std::istringstream ovm_text(hexable::io::write_ovm(hexable::hex_mesh_to_ovm(r.mesh)));
  const auto ovm = hexable::hex_mesh_from_ovm(hexable::io::read_ovm(ovm_text, "w.ovm"), "w.ovm");
  RC_ASSERT(ovm.mesh.points == r.mesh.points);
  RC_ASSERT(ovm.mesh.hexes.size() == r.mesh.hexes.size());
  for (std::size_t h = 0; h < r.mesh.hexes.size(); ++h) {
    auto a = ovm.mesh.hexes[h], b = r.mesh.hexes[h];
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    RC_ASSERT(a == b);
  }
  RC_ASSERT(faces_of(ovm.mesh) == faces_of(r.mesh));
  const auto x = hexable::analyze_hex_mesh(ovm.mesh), y = hexable::analyze_hex_mesh(r.mesh);
  RC_ASSERT(x.interior_edge_valence == y.interior_edge_valence);
  RC_ASSERT(x.graph.nodes == y.graph.nodes);
}

}  // namespace
