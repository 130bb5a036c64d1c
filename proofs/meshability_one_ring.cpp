// The one-ring seamless-map test (core/param/one_ring.h; thesis 7.5.1 restricted to a vertex
// star, 7.6.1 "Vertex Meshability") beside the table verdict of the local check
// (core/repair/check/meshability.h) on hex-induced fields (core/mesh/hex_to_tet.h, exact
// matchings), which are meshable by construction: every used vertex must pass the one-ring test,
// and the claim counts, by node class, where the two verdicts agree and disagree (a disagreement
// here is a miss of the table verdict, listed in the notes, and must be a vertex beyond the
// tables' bounds: core/field/node_type_miss.h), with floors per class. Inputs: edge fans of valence 3-6,
// jittered and twisted grids, pillowed grids and tet splits of Delaunay meshes (cells far from
// cubes), each field written as a field file and read back. Random repaired fields are not in the
// claim: docs/meshability.md says why.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <map>

#include "core/cgal/random_hex_mesh.h"
#include "core/field/field_io.h"
#include "core/field/node_type_miss.h"
#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_to_tet.h"
#include "core/param/one_ring.h"
#include "core/repair/check/meshability.h"
#include "core/util/error.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;

struct Counts {
  std::map<std::string, std::array<int, 2>> by_class;  // agree, disagree
  std::map<std::string, int> disagreement;              // by why the tables reject (node_type_miss.h)
  int tested = 0, solved = 0, boundary = 0, nodes = 0, turns = 0;
};

// Whether a boundary edge of even valence other than 2 (the boundary folding back onto its own
// plane: valence 4 is a slit) ends at v. The one-ring test does not put such an edge on a frame
// axis (its two faces lie in one plane, which fixes no direction in it), so the map's sector
// lengths on either side of it need not be quarter turns, and only the edge angles are compared
// there (docs/meshability.md, "Limits").
bool at_slit(const TetMesh& m, const FieldGraph& g, int v) {
  for (int e : singular_edges_at(m, g, v))
    if (g.types[e].boundary && g.types[e].valence % 2 == 0 && g.types[e].valence != 2) return true;
  return false;
}

// Why the table verdict rejects vertex r.vertex: the type miss of its unmatched node, else its
// node class (the claim's fields have no non-meshable edge or polar sector).
std::string rejection(const FieldFile& in, const OctField& f, const Meshability& t, const SignatureTable& table,
                      const FieldNode* n) {
  if (n == nullptr) return "not a node";
  if (n->cls != NodeClass::unmatched) return node_class_name(n->cls);
  return type_miss_name(node_type_miss(in.mesh, f, table, t.graph, n->vertex).miss);
}

// The field as a file, read back: the claim checks what `hexable check --one-ring` reads.
FieldFile round_trip(const HexSplit& s) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hexable_meshability_one_ring_" + std::to_string(getpid()) + ".vtk")).string();
  std::ofstream(path) << write_field_vtk(s.mesh, OctField{s.frames, s.matching});
  FieldFile back = read_field(path);
  std::filesystem::remove(path);
  return back;
}

void compare(const HexMesh& h, const std::string& what, const SignatureTable& table, Counts& c,
             hexable::proofs::Verdict& v) {
  const FieldFile in = round_trip(split_hexes(h.points, h.hexes));
  const OctField f = in.field(what);
  const Meshability table_verdict = check_meshability(in.mesh, f, table);
  std::map<int, const FieldNode*> node;
  for (const FieldNode& n : table_verdict.graph.nodes) node[n.vertex] = &n;
  std::vector<int> all;
  for (int x = 0; x < in.mesh.num_vertices(); ++x)
    if (in.mesh.vert_offset[x] < in.mesh.vert_offset[x + 1]) all.push_back(x);
  const auto results = one_ring_tests(in.mesh, f, table_verdict.graph.types, all);
  for (const OneRingResult& r : results) {
    v.check(r.passed, what + ": " + vert_name(r.vertex) + " fails the one-ring test: " + r.reason);
    if (r.passed && r.boundary && !at_slit(in.mesh, table_verdict.graph, r.vertex)) {
      // The boundary's turn in the map is the hex vertex's, which the frames of a hex-induced
      // field read exactly.
      const int read = frames_boundary_turn(in.mesh, f, table_verdict.graph.types, r.vertex);
      c.turns += v.check(std::abs(r.boundary_turn - read) < 1e-6, what + ": " + vert_name(r.vertex) + " boundary turn " +
                                                                     std::to_string(r.boundary_turn) + " in the map, " +
                                                                     std::to_string(read) + " by the frames");
    }
    const auto it = node.find(r.vertex);
    const std::string cls = std::string(r.boundary ? "boundary " : "interior ") +
                            (it == node.end() ? "not a node" : node_class_name(it->second->cls));
    const bool agree = (table_verdict.vertex_ok[r.vertex] != 0) == r.passed;
    c.by_class[cls][agree ? 0 : 1]++;
    if (!agree) {
      // Every vertex passes the one-ring test here, so the tables rejected it: the one
      // disagreement a hex-induced field may show is a vertex beyond the tables' bounds
      // (docs/meshability.md, "Why a node has no type"); any other is a miss of the tables.
      const std::string why = rejection(in, f, table_verdict, table, it == node.end() ? nullptr : it->second);
      c.disagreement[why]++;
      v.check(why == "beyond_bounds", what + ": " + vert_name(r.vertex) + " (" + cls + ") passes the one-ring test, the tables reject it: " + why);
      v.note("disagreement: " + what + " " + vert_name(r.vertex) + " (" + cls + "): table " +
             (table_verdict.vertex_ok[r.vertex] ? "meshable" : "not meshable") + " (" + why + "), one-ring " +
             (r.passed ? "pass" : "fail"));
    }
    c.tested++, c.solved += r.passed && !r.exact && r.newton_steps > 0, c.boundary += r.boundary;
    c.nodes += it != node.end();
  }
}

}  // namespace

HEXABLE_CLAIM(meshability_one_ring,
              "Every vertex of a hex-induced field passes the one-ring seamless-map test (a conforming, locally "
              "injective map of its star reproducing the field's edge valences), and its verdicts are "
              "compared with the table verdict of the local check by node class",
              "thesis 7.5.1 (eqs. 7.1-7.2), 7.6.1 Vertex Meshability, 4.3", true) {
  const SignatureTable table = load_signature_tables(ctx.data_dir + "/vertex_types/interior.json");
  Counts c;
  for (int valence = 3; valence <= 6; ++valence) compare(hex_edge_fan(valence, 1), "edge fan " + std::to_string(valence), table, c, v);
  compare(jittered_grid(2, 2, 2, 0.2, ctx.seed), "jittered grid", table, c, v);
  compare(twisted(jittered_grid(2, 2, 2, 0.1, ctx.seed + 1), 0.5), "twisted grid", table, c, v);
  Rng rng(ctx.seed);
  compare(random_pillow(structured_grid(2, 2, 2), rng, 3), "pillowed grid", table, c, v);
  for (std::uint64_t seed : {ctx.seed, ctx.seed + 1}) {
    Rng split_rng(seed);
    compare(random_tet_split(split_rng, 7), "tet split " + std::to_string(seed), table, c, v);
  }
  for (const auto& [cls, n] : c.by_class)
    v.note(cls + ": " + std::to_string(n[0]) + " agree, " + std::to_string(n[1]) + " disagree");
  v.floor(c.tested, 700, "vertices tested");
  v.floor(c.solved, 250, "vertices whose map was optimised (not conforming at the start)");
  v.floor(c.boundary, 350, "boundary vertices");
  v.floor(c.turns, 350, "boundary vertices whose turn in the map is the frames'");
  v.floor(c.nodes, 100, "nodes of the singularity graph");
  // Both verdicts compared on each class the inputs exercise (seed 1: 316, 96, 363, 27 agree).
  v.floor(c.by_class["boundary not a node"][0], 250, "boundary vertices off the graph, both verdicts meshable");
  v.floor(c.by_class["boundary valid"][0], 70, "typed boundary nodes, both verdicts meshable");
  v.floor(c.by_class["interior not a node"][0], 280, "interior vertices off the graph, both verdicts meshable");
  v.floor(c.by_class["interior valid"][0], 15, "typed interior nodes, both verdicts meshable");
  // The ends of the valence-6 fan's edge: an interior edge of valence 6 at a boundary node.
  v.floor(c.disagreement["beyond_bounds"], 2, "vertices beyond the tables' bounds that the one-ring test passes");
}
