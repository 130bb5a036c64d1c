// Eq. 2.3 (thesis 2.1.4) on the locally meshable fields hexable produces: every field whose
// singularity graph has only valid, typed nodes (core/field/field_hopf_poincare.h) has an
// octahedral Hopf-Poincare sum of 0. The fields:
//  - hex-induced fields (24 tetrahedra per hexahedron, the hex transitions as matchings) of
//    seeded random hex meshes with a valid split; where the field's edge types are the hex
//    mesh's, every node at a hex vertex of a table type must also be valid with that type (from
//    the hex vertex's link) among the types the field shows, and every node at a hex vertex
//    outside the tables not valid;
//  - chart-merged fields (thesis 5.1, merge --from-hex) of small random hex meshes;
//  - repaired uniform random fields on a tet mesh of the unit ball (step (0) + (1)-(5)).
// Each field is written as a field file (core/field/field_io.h) and read back, and the graph is
// computed afresh from the frames and matchings read. The number of fields with a defined sum is
// counted, and a floor on it asserted, per source.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/cgal/domain_mesh.h"
#include "core/cgal/random_hex_mesh.h"
#include "core/field/field_hopf_poincare.h"
#include "core/field/field_io.h"
#include "core/field/random_field.h"
#include "core/merge/inputs/from_hex.h"
#include "core/merge/merge_pipeline.h"
#include "core/mesh/hex_analysis.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/mesh/tet_edit.h"
#include "core/repair/correction_driver.h"
#include "core/util/error.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;

struct FieldTally {
  int fields = 0, defined = 0;
};

// A field as written to `path` and read back, with its graph.
struct FieldBack {
  FieldFile file;
  OctField field;
  FieldGraph graph;
};

// Writes the field (m, f) to `path`, reads it back and checks eq. 2.3 on the field read, when
// defined; the tally counts both.
FieldBack check_field(hexable::proofs::Verdict& v, const TetMesh& m, const OctField& f, const SignatureTable& table,
                      const std::string& path, const std::string& name, FieldTally& tally) {
  ++tally.fields;
  std::ofstream(path) << write_field_vtk(m, f);
  FieldBack back;
  back.file = read_field(path);
  back.field = back.file.field(path);
  back.graph = field_singularity_graph(back.file.mesh, back.field, table);
  const std::optional<HexHopfPoincare> hp = field_hopf_poincare(back.graph);
  if (!hp) return back;
  ++tally.defined;
  v.check(hp->total().is_zero(), name + ": eq. 2.3 gives " + hp->total().str() + " (nodes " + hp->node_terms.str() +
                                      ", arcs " + hp->arc_terms.str() + ")");
  return back;
}

// True when the field's edge types are the hex mesh's (every hex edge with its index, every
// other edge regular): on distorted meshes the geometry-read boundary types can differ
// (field_hex_induced_graph), and then the field's nodes are other vertices than the hex's.
bool same_edges(const HexAnalysis& a, const TetMesh& m, const FieldGraph& g) {
  std::vector<char> hex_edge(m.num_edges(), 0);
  for (int e = 0; e < a.topo.num_edges(); ++e) {
    const int te = find_edge(m, a.topo.edge_vertices[e][0], a.topo.edge_vertices[e][1]);
    if (te < 0 || g.types[te].kind == EdgeKind::compound || g.types[te].index4 != edge_index4(a.topo, e))
      return false;
    hex_edge[te] = 1;
  }
  for (int te = 0; te < m.num_edges(); ++te)
    if (!hex_edge[te] && g.types[te].kind != EdgeKind::regular) return false;
  return true;
}

std::string tally_line(const std::string& what, const FieldTally& t) {
  return what + ": " + std::to_string(t.defined) + " of " + std::to_string(t.fields) +
         " fields with only valid, typed nodes, eq. 2.3 = 0 on each";
}

}  // namespace

HEXABLE_CLAIM(field_hopf_poincare,
              "Every locally meshable field hexable produces (hex-induced, chart-merged, repaired random fields) "
              "satisfies eq. 2.3 with node terms from the nodes' vertex types",
              "thesis 2.1.4 eq. 2.3, 2.1.3, 7.2.3", true) {
  const SignatureTable table = load_signature_tables(ctx.data_dir + "/vertex_types");
  Rng rng(ctx.seed);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hexable_field_hopf_poincare_" + std::to_string(getpid()) + ".vtk")).string();

  // Hex-induced fields: locally meshable by construction, so every node must be typed.
  FieldTally induced;
  int same = 0, typed_nodes = 0, hex_type_found = 0, outside = 0, missed = 0;
  for (int i = 0; i < 60; ++i) {
    const std::uint64_t seed = rng.fork();
    Rng mesh_rng(seed);
    const RandomHexMesh r = random_hex_mesh(mesh_rng);
    const std::string name = "hex mesh " + std::to_string(i) + " (seed " + std::to_string(seed) + ", " + r.recipe + ")";
    const HexAnalysis a = analyze_hex_mesh(r.mesh, table.types.get());
    if (!a.nonmanifold_vertices.empty()) continue;
    HexSplit s;
    try {
      s = split_hexes(r.mesh.points, r.mesh.hexes);
    } catch (const Error&) {
      continue;  // flat or inverted cells: no split (field_hex_induced_graph counts them)
    }
    const FieldBack back = check_field(v, s.mesh, OctField{s.frames, s.matching}, table, path, name, induced);
    const TetMesh& m = back.file.mesh;
    const OctField& f = back.field;
    const FieldGraph& g = back.graph;
    if (!same_edges(a, m, g)) continue;
    ++same;
    for (const FieldNode& n : g.nodes) {
      const VertexTypeEntry* hex_type = a.vertex_type[n.vertex];
      if (!hex_type) {  // a hex vertex outside the tables: no type may be found either
        ++outside;
        v.check(n.cls != NodeClass::valid, name + ": " + vert_name(n.vertex) + " is outside the tables but valid");
        continue;
      }
      if (n.cls != NodeClass::valid) {  // a lookup miss: counted, none allowed (docs/fields.md, "Findings")
        ++missed;
        v.note(name + ": " + vert_name(n.vertex) + " (hex type " + hex_type->id + ") is a " + node_class_name(n.cls) +
               " node: the lookup missed its type");
        continue;
      }
      ++typed_nodes;
      bool found = false;
      for (int t : node_type_candidates(m, f, table, g, n)) found = found || node_type_id(table, n.boundary, t) == hex_type->id;
      hex_type_found += found;
      v.check(found, name + ": " + vert_name(n.vertex) + " is of type " + hex_type->id + ", not among the field's");
    }
  }
  v.check(induced.defined >= 20, "only " + std::to_string(induced.defined) + " hex-induced fields checked");
  v.check(typed_nodes >= 500, "only " + std::to_string(typed_nodes) + " hex-induced nodes compared with their hex type");
  // Every hex vertex in the tables is typed: no boundary lookup may miss one.
  v.check(missed == 0,
          std::to_string(missed) + " of " + std::to_string(typed_nodes + missed) + " hex vertices in the tables not typed");
  v.note(tally_line("hex-induced", induced) + "; on the " + std::to_string(same) + " whose edge types are the hex "
         "mesh's, " + std::to_string(hex_type_found) + " of " + std::to_string(typed_nodes) +
         " with the hex vertex's type among their candidates; " + std::to_string(outside) +
         " nodes at hex vertices outside the tables, none valid; " + std::to_string(missed) +
         " lookups missed a node whose hex vertex is in the tables");

  // Chart-merged fields of small hex meshes.
  FieldTally merged;
  for (int i = 0; i < 8; ++i) {
    const std::uint64_t seed = rng.fork();
    Rng r(seed);
    const HexMesh hex = random_grid(r, 3);
    HexMergeInput in;
    try {
      in = merge_problem_from_hex(hex);
    } catch (const Error&) {
      continue;
    }
    const MergeRun run = run_merge(in.problem);
    if (!run.feasible()) continue;
    check_field(v, run.problem.mesh, run.field, table, path, "merged grid (seed " + std::to_string(seed) + ")", merged);
  }
  v.check(merged.defined >= 4, "only " + std::to_string(merged.defined) + " chart-merged fields checked");
  v.note(tally_line("chart-merged", merged));

  // Repaired random fields on a ball.
  FieldTally repaired;
  DomainMeshOptions o;
  o.cell_size = 0.3;
  o.seed = 1;
  const TetSoup soup = mesh_simple_domain(SimpleDomain::ball, o);
  for (std::uint64_t k = 0; k < 3; ++k) {
    TetMesh m = build_tet_mesh(soup.points, soup.tets);
    OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), ctx.seed + k));
    CorrectionOptions opt;
    opt.tightening.seed = ctx.seed;
    correct_field(m, f, table, opt);
    compact_unused_vertices(m);  // as `hexable repair -o` writes it
    check_field(v, m, f, table, path, "repaired ball, random seed " + std::to_string(ctx.seed + k), repaired);
  }
  std::remove(path.c_str());
  v.check(repaired.defined >= 2, "only " + std::to_string(repaired.defined) + " repaired fields checked");
  v.note(tally_line("repaired random balls", repaired));
}
