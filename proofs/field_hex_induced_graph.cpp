// Hex-mesh-induced octahedral fields (thesis 4.3, "IGM induced frame fields") reproduce the hex
// mesh's singularity graph: split each hexahedron into 24 tetrahedra, give every tetrahedron the
// orthonormalised frame of its hexahedron and the hex mesh's own transitions as matchings; then
// the field's singular edges, with their indices from holonomy and angle defect (thesis 4.2,
// 5.1.1 C3), are exactly the singular hex edges, with (4 - val)/4 inside and (2 - val)/4 on the
// boundary; its arcs are the hex arcs, its nodes the hex nodes with the same signature; and eq.
// 2.3 evaluated on the field's graph (node terms from the hex count at each field node, arc terms
// from the field's arcs) sums to 0. Derived matchings (closest element to F_j^T F_i) agree with
// the transitions on most but not all random meshes: the split of Delaunay tetrahedra into hexes
// distorts them by more than 45 degrees in places; the note reports how often.
#include <algorithm>
#include <map>

#include "core/cgal/random_hex_mesh.h"
#include "core/field/singularity_graph.h"
#include "core/mesh/hex_analysis.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/error.h"
#include "core/util/rational.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;

using ArcKey = std::tuple<std::vector<int>, int, bool>;  // sorted tet edges, index4, closed

std::vector<ArcKey> hex_arcs(const HexTopology& topo, const SingularityGraph& g, const TetMesh& m) {
  std::vector<ArcKey> arcs;
  for (const SingularArc& a : g.arcs) {
    std::vector<int> edges;
    for (int e : a.edges) edges.push_back(find_edge(m, topo.edge_vertices[e][0], topo.edge_vertices[e][1]));
    std::sort(edges.begin(), edges.end());
    arcs.emplace_back(edges, a.index_quarters, a.closed);
  }
  std::sort(arcs.begin(), arcs.end());
  return arcs;
}

std::vector<ArcKey> field_arcs(const FieldGraph& g) {
  std::vector<ArcKey> arcs;
  for (const FieldArc& a : g.arcs) {
    std::vector<int> edges(g.edges(a).begin(), g.edges(a).end());
    std::sort(edges.begin(), edges.end());
    arcs.emplace_back(edges, a.index4, a.closed);
  }
  std::sort(arcs.begin(), arcs.end());
  return arcs;
}

// Compares the field of `split` with matchings `matching` against the hex mesh; returns the
// first difference or "".
std::string compare(const HexAnalysis& a, const HexSplit& s, const std::vector<Oct>& matching,
                    const SignatureTable& table, Rational* hopf_poincare) {
  const TetMesh& m = s.mesh;
  const FieldGraph g = field_singularity_graph(m, {s.frames, matching}, table);
  const HexTopology& topo = a.topo;
  std::vector<char> hex_edge(m.num_edges(), 0);
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int te = find_edge(m, topo.edge_vertices[e][0], topo.edge_vertices[e][1]);
    if (te < 0) return "hex edge " + std::to_string(e) + " is not a tet edge";
    hex_edge[te] = 1;
    const EdgeType& t = g.types[te];
    if (t.kind == EdgeKind::compound || t.index4 != edge_index_quarters(topo, e))
      return "hex edge " + std::to_string(e) + " (valence " + std::to_string(topo.edge_valence[e]) +
             (topo.edge_boundary[e] ? ", boundary" : "") + "): field gives " + edge_kind_name(t.kind) +
             " index " + quarter_string(t.index4);
  }
  for (int te = 0; te < m.num_edges(); ++te)
    if (!hex_edge[te] && g.types[te].kind != EdgeKind::regular) return edge_name(te) + " inside a hexahedron is singular";
  if (hex_arcs(topo, a.graph, m) != field_arcs(g))
    return "arcs differ: hex " + std::to_string(a.graph.arcs.size()) + ", field " + std::to_string(g.arcs.size());
  std::vector<int> nodes;
  Rational total = 0;
  for (const FieldNode& n : g.nodes) {
    nodes.push_back(n.vertex);
    if (n.cls == NodeClass::compound || n.cls == NodeClass::zipper || n.cls == NodeClass::turning_point)
      return vert_name(n.vertex) + ": a " + std::string(node_class_name(n.cls)) + " node";
    int val3 = 0, val5 = 0;
    for (int k = topo.vertex_edge_offsets[n.vertex]; k < topo.vertex_edge_offsets[n.vertex + 1]; ++k) {
      const int e = topo.vertex_edges[k];
      if (topo.edge_boundary[e]) continue;
      val3 += topo.edge_valence[e] == 3;
      val5 += topo.edge_valence[e] == 5;
    }
    if (n.plus != val3 || n.minus != val5) return vert_name(n.vertex) + ": node signature differs";
    const int hexes = topo.hex_valence(n.vertex);
    total += n.boundary ? (Rational(1) - Rational(hexes, 4)) * Rational(1, 2) : Rational(1) - Rational(hexes, 8);
  }
  for (const FieldArc& arc : g.arcs)
    if (!arc.closed) total -= Rational(arc.index4, 4);
  std::sort(nodes.begin(), nodes.end());
  if (nodes != a.graph.nodes) return "nodes differ: hex " + std::to_string(a.graph.nodes.size()) + ", field " + std::to_string(nodes.size());
  *hopf_poincare = total;
  return "";
}

// Alignment of the induced field (thesis 5.1.1 C1, C2): every boundary tetrahedron's outward
// normal is nearest to the parametric normal axis of its hex face, and every boundary hex edge to its
// parametric axis. Distorted hexahedra can break it, and then the boundary edge types of eq. 5.2
// (which read the axes from the geometry) are not the hex ones.
bool boundary_aligned(const HexSplit& s, const HexMesh& hex) {
  const TetMesh& m = s.mesh;
  // Boundary edges too: each is nearest to its parametric axis in its hexahedron's frame.
  constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (std::size_t h = 0; h < hex.hexes.size(); ++h)
    for (const auto& e : hex_local::kEdges) {
      const int te = find_edge(m, hex.hexes[h][e[0]], hex.hexes[h][e[1]]);
      if (!m.edge_boundary[te]) continue;
      const Vec3 &a = hex.points[hex.hexes[h][e[0]]], &b = hex.points[hex.hexes[h][e[1]]];
      Vec3 param{};
      for (int k = 0; k < 3; ++k) param[k] = kCorner[e[1]][k] - kCorner[e[0]][k];
      if (closest_dir(rotate_inverse(s.frames[24 * h], {b[0] - a[0], b[1] - a[1], b[2] - a[2]})) != closest_dir(param))
        return false;
    }
  for (int h = 0; h < m.num_half_faces(); ++h) {
    if (m.opposite[h] >= 0) continue;
    const int t = h / 4;
    if (closest_dir(rotate_inverse(s.frames[t], m.half_face_normal(h))) != kHexFaceNormal[(t % 24) / 4]) return false;
  }
  return true;
}

}  // namespace

HEXABLE_CLAIM(field_hex_induced_graph,
              "The field induced by a hex mesh (24 tets per hex, hex frames and transitions) has "
              "exactly the hex mesh's singular edges with their indices, its arcs and nodes with "
              "their signatures, and eq. 2.3 on the field's graph sums to 0; on 300 random hex meshes "
              "(those with a valid split and an aligned field) and edge fans of valence 3..7",
              "thesis 4.2-4.3 (lines 330-400), 5.1.1 eq. 5.1-5.2, 2.1.4 eq. 2.3", true) {
  Rng rng(ctx.seed);
  const SignatureTable table = load_interior_signatures(ctx.data_dir + "/vertex_types/interior.json");
  int meshes = 0, skipped = 0, derived_agree = 0, singular = 0, degenerate = 0, misaligned = 0;
  long tets = 0;
  std::map<int, int> valences;
  // The random meshes, then edge fans of valence 3..7 (the high valences that random meshes only
  // give with distorted cells) and jittered grids.
  std::vector<RandomHexMesh> fixed;
  for (int val = 3; val <= 7; ++val)
    for (int layers = 1; layers <= 2; ++layers) {
      const HexMesh c = hex_edge_fan(val, layers);
      fixed.push_back({{c.points, c.hexes}, "edge fan of valence " + std::to_string(val) + ", " + std::to_string(layers) + " layers"});
    }
  const HexMesh grid = jittered_grid(3, 3, 2, 0.25, ctx.seed);
  fixed.push_back({{grid.points, grid.hexes}, "jittered 3x3x2 grid"});
  const int kRandom = 300;
  for (int i = 0; i < kRandom + static_cast<int>(fixed.size()); ++i) {
    const std::uint64_t seed = rng.fork();
    Rng mesh_rng(seed);
    const RandomHexMesh r = i < kRandom ? random_hex_mesh(mesh_rng) : fixed[i - kRandom];
    const std::string name = "mesh " + std::to_string(i) + " (seed " + std::to_string(seed) + ", " + r.recipe + ")";
    const HexAnalysis a = analyze_hex_mesh(r.mesh);
    if (!a.nonmanifold_vertices.empty()) {
      ++skipped;
      continue;
    }
    HexSplit s;
    try {
      s = split_hexes(r.mesh.points, r.mesh.hexes);
    } catch (const Error& e) {
      v.check(i < kRandom, name + ": " + e.what());
      ++degenerate;  // flat or inverted cells (pillow layers): no geometric split
      continue;
    }
    if (!boundary_aligned(s, r.mesh)) {
      v.check(i < kRandom, name + ": induced field not aligned");
      ++misaligned;
      continue;
    }
    ++meshes;
    tets += s.mesh.num_tets();
    Rational hp;
    const std::string diff = compare(a, s, s.matching, table, &hp);
    v.check(diff.empty(), name + ": " + diff);
    if (diff.empty()) v.check(hp.is_zero(), name + ": eq. 2.3 on the field graph gives " + hp.str());
    for (const auto& [val, n] : a.interior_edge_valence)
      if (val != 4) valences[val] += n, singular += n;
    const OctField derived = field_from_frames(s.mesh, s.frames);
    derived_agree += derived.matching == s.matching;
  }
  v.note(std::to_string(degenerate) + " meshes with flat or inverted cells and " + std::to_string(misaligned) +
         " whose induced field is not aligned (C1, C2) skipped");
  v.check(meshes >= 20, "only " + std::to_string(meshes) + " meshes checked");
  v.note(std::to_string(meshes) + " hex meshes (" + std::to_string(skipped) + " with non-manifold links skipped), " +
         std::to_string(tets) + " tetrahedra, " + std::to_string(singular) + " interior singular hex edges");
  std::string hist;
  for (const auto& [val, n] : valences) hist += " " + std::to_string(val) + ":" + std::to_string(n);
  v.note("interior singular valences:" + hist);
  v.note("derived matchings equal the hex transitions on " + std::to_string(derived_agree) + " of " +
         std::to_string(meshes) + " meshes");
}
