// Hex-mesh-induced octahedral fields (thesis 4.3, "IGM induced frame fields") reproduce the hex
// mesh's singularity graph exactly, whatever the geometry: split each hexahedron into 24
// tetrahedra whose charts are the parametric chart of the hexahedron and whose matchings are the
// exact axis maps across quads (core/mesh/hex_to_tet.h); then the field's singular edges, with
// their indices from holonomy and angle (thesis 4.2, 5.1.1 C3), are exactly the singular hex
// edges, with (4 - val)/4 inside and (2 - val)/4 on the boundary; its arcs are the hex arcs, its
// nodes the hex nodes with the same signature; and eq. 2.3 evaluated on the field's graph (node
// terms from the hex count at each field node, arc terms from the field's arcs) sums to 0.
// Checked on every generated mesh with a valid split: random hex meshes as generated, jittered,
// and twisted and jittered (cells far from cubes, where matchings derived from the frames by
// closest() are wrong; the note says on how many). The field compared is the one read back from
// the field file written for it (core/field/field_io.h), not the split in memory. Interior edges of valence 8, 12, ... have the
// identity as holonomy (the double cover knows the rotation mod a full turn, README,
// `merge_from_hex`): where the field reads such an edge regular, the mesh is counted, its other
// edges are still compared, and its arcs, nodes and eq. 2.3 are not.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/cgal/random_hex_mesh.h"
#include "core/field/field_io.h"
#include "core/field/singularity_graph.h"
#include "core/mesh/generate/distort.h"
#include "core/mesh/hex_analysis.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/error.h"
#include "core/util/rational.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;

// The hex arcs and the field arcs correspond one to one (both traced by
// core/topology/arc_tracing.h): the tet edges of each hex arc are all the edges of one field
// arc, of the same index, kind and closedness. `tet_edge` maps hex edges to tet edges.
bool same_arcs(const SingularArcs& hex, const SingularArcs& field, const std::vector<int>& tet_edge) {
  if (hex.arcs.size() != field.arcs.size()) return false;
  std::vector<char> matched(field.arcs.size(), 0);
  for (const SingularArc& a : hex.arcs) {
    const int id = field.edge_arc[tet_edge[hex.edges(a)[0]]];
    if (id < 0 || matched[id]) return false;
    matched[id] = 1;
    const SingularArc& b = field.arcs[id];
    if (b.num_edges != a.num_edges || b.index4 != a.index4 || b.boundary != a.boundary || b.closed != a.closed) return false;
    for (int e : hex.edges(a))
      if (field.edge_arc[tet_edge[e]] != id) return false;
  }
  return true;
}

struct Comparison {
  std::string diff;        // the first difference, or ""
  int full_turn = 0;       // interior hex edges of valence 8, 12, ... that the field reads regular
  Rational hopf_poincare;  // eq. 2.3 on the field's graph, when compared
};

Comparison differ(std::string what) {
  Comparison c;
  c.diff = std::move(what);
  return c;
}

// Compares field `f` on the split mesh `m` against the hex mesh.
Comparison compare(const HexAnalysis& a, const TetMesh& m, const OctField& f, const SignatureTable& table) {
  Comparison c;
  // C1 (thesis 5.1.1): every boundary face's normal is nearest to its quad's parametric normal.
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] < 0 && closest_dir(rotate_inverse(f.frames[h / 4], m.half_face_normal(h))) != kHexFaceNormal[(h / 4 % 24) / 4])
      return differ(tet_name(h / 4) + ": boundary face not aligned with its quad's normal");
  const FieldGraph g = field_singularity_graph(m, f, table);
  const HexTopology& topo = a.topo;
  std::vector<char> hex_edge(m.num_edges(), 0);
  std::vector<int> tet_edge(topo.num_edges());
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int te = tet_edge[e] = find_edge(m, topo.edge_vertices[e][0], topo.edge_vertices[e][1]);
    if (te < 0) return differ("hex edge " + std::to_string(e) + " is not a tet edge");
    hex_edge[te] = 1;
    const EdgeType& t = g.types[te];
    const int val = topo.edge_valence[e];
    if (!topo.edge_boundary[e] && val >= 8 && val % 4 == 0 && t.kind == EdgeKind::regular) {
      ++c.full_turn;
      continue;
    }
    if (t.kind == EdgeKind::compound || t.index4 != edge_index4(topo, e))
      return differ("hex edge " + std::to_string(e) + " (valence " + std::to_string(val) +
              (topo.edge_boundary[e] ? ", boundary" : "") + "): field gives " + edge_kind_name(t.kind) +
              " index " + quarter_string(t.index4));
  }
  for (int te = 0; te < m.num_edges(); ++te)
    if (!hex_edge[te] && g.types[te].kind != EdgeKind::regular) return differ(edge_name(te) + " inside a hexahedron is singular");
  if (c.full_turn > 0) return c;
  if (!same_arcs(a.graph, g, tet_edge))
    return differ("arcs differ: hex " + std::to_string(a.graph.arcs.size()) + ", field " + std::to_string(g.arcs.size()));
  std::vector<int> nodes;
  Rational total = 0;
  for (const FieldNode& n : g.nodes) {
    nodes.push_back(n.vertex);
    if (n.cls == NodeClass::compound || n.cls == NodeClass::zipper || n.cls == NodeClass::turning_point)
      return differ(vert_name(n.vertex) + ": a " + std::string(node_class_name(n.cls)) + " node");
    int val3 = 0, val5 = 0;
    for (int k = topo.vertex_edge_offsets[n.vertex]; k < topo.vertex_edge_offsets[n.vertex + 1]; ++k) {
      const int e = topo.vertex_edges[k];
      if (topo.edge_boundary[e]) continue;
      val3 += topo.edge_valence[e] == 3;
      val5 += topo.edge_valence[e] == 5;
    }
    if (n.plus != val3 || n.minus != val5) return differ(vert_name(n.vertex) + ": node signature differs");
    const int hexes = topo.hex_valence(n.vertex);
    total += n.boundary ? (Rational(1) - Rational(hexes, 4)) * Rational(1, 2) : Rational(1) - Rational(hexes, 8);
  }
  total -= Rational(g.open_index4_sum(), 4);
  std::sort(nodes.begin(), nodes.end());
  if (nodes != a.graph.nodes)
    return differ("nodes differ: hex " + std::to_string(a.graph.nodes.size()) + ", field " + std::to_string(nodes.size()));
  c.hopf_poincare = total;
  return c;
}

}  // namespace

HEXABLE_CLAIM(field_hex_induced_graph,
              "The field induced by a hex mesh (24 tets per hex, charts and matchings from the hex "
              "combinatorics) has exactly the hex mesh's singular edges with their indices, its arcs "
              "and nodes with their signatures, and eq. 2.3 on the field's graph sums to 0; on every "
              "random hex mesh with a valid split among 450 (as generated, jittered, twisted)",
              "thesis 4.2-4.3, 5.1.1 eq. 5.1-5.2, 2.1.4 eq. 2.3", true) {
  Rng rng(ctx.seed);
  const SignatureTable table = load_signature_tables(ctx.data_dir + "/vertex_types/interior.json");
  int generated = 0, nonmanifold = 0, invalid = 0, compared = 0, full_turn_meshes = 0, derived_wrong = 0;
  long tets = 0;
  std::map<int, int> valences;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hexable_field_hex_induced_" + std::to_string(getpid()) + ".vtk")).string();
  constexpr int kRandom = 150;
  for (int i = 0; i < kRandom; ++i) {
    const std::uint64_t seed = rng.fork();
    Rng mesh_rng(seed);
    const RandomHexMesh base = random_hex_mesh(mesh_rng);
    const double angle = mesh_rng.uniform(0.5, 1.5);
    const std::pair<HexMesh, std::string> variants[3] = {
        {base.mesh, "as generated"},
        {jittered(base.mesh, mesh_rng, 0.3), "jittered by 0.3"},
        {jittered(twisted(base.mesh, angle), mesh_rng, 0.15), "twisted by " + std::to_string(angle) + " rad, jittered by 0.15"}};
    for (const auto& [mesh, how] : variants) {
      ++generated;
      const std::string name = "mesh " + std::to_string(i) + " (seed " + std::to_string(seed) + ", " + base.recipe + ", " + how + ")";
      const HexAnalysis a = analyze_hex_mesh(mesh);
      if (!a.nonmanifold_vertices.empty()) {
        ++nonmanifold;  // no hex-mesh graph to compare against (thesis 2.1.3)
        continue;
      }
      HexSplit s;
      try {
        s = split_hexes(mesh.points, mesh.hexes);
      } catch (const Error& e) {
        // Inverted, flat or too concave cells: the clear error names the hexahedron.
        v.check(std::string(e.what()).starts_with("h"), name + ": split error without a hexahedron: " + e.what());
        ++invalid;
        continue;
      }
      std::ofstream(path) << write_field_vtk(s.mesh, OctField{s.frames, s.matching});
      const FieldFile back = read_field(path);
      ++compared;
      tets += back.mesh.num_tets();
      const Comparison c = compare(a, back.mesh, back.field(path), table);
      v.check(c.diff.empty(), name + ": " + c.diff);
      if (c.diff.empty() && c.full_turn == 0)
        v.check(c.hopf_poincare.is_zero(), name + ": eq. 2.3 on the field graph gives " + c.hopf_poincare.str());
      full_turn_meshes += c.full_turn > 0;
      for (const auto& [val, n] : a.interior_edge_valence)
        if (val != 4) valences[val] += n;
      derived_wrong += back.frame_disagreements > 0;
    }
  }
  std::remove(path.c_str());
  v.check(compared >= 200, "only " + std::to_string(compared) + " meshes compared");
  v.check(derived_wrong >= 20, "only " + std::to_string(derived_wrong) + " meshes distorted enough to defeat closest()");
  v.note(std::to_string(compared) + " of " + std::to_string(generated) + " hex meshes compared (" + std::to_string(tets) +
         " tetrahedra); " + std::to_string(invalid) + " without a valid split (inverted, flat or too concave cells), " +
         std::to_string(nonmanifold) + " with non-manifold vertex links");
  v.note(std::to_string(full_turn_meshes) + " meshes with interior edges of valence 8, 12, ... read regular (identity "
         "holonomy): their other edges compared, arcs, nodes and eq. 2.3 not");
  std::string hist;
  for (const auto& [val, n] : valences) hist += " " + std::to_string(val) + ":" + std::to_string(n);
  v.note("interior singular valences:" + hist);
  v.note("matchings derived by closest() from the frames differ from the exact ones on " + std::to_string(derived_wrong) +
         " of " + std::to_string(compared) + " meshes");
}
