// The one-ring seamless-map test (core/param/one_ring.h; thesis 7.5.1 restricted to a vertex
// star, 7.6.1 "Vertex Meshability") beside the table verdict of the local check
// (core/repair/check/meshability.h) on hex-induced fields (core/mesh/hex_to_tet.h, exact
// matchings), which are meshable by construction: every used vertex must pass the one-ring test,
// and the claim counts, by node class, where the two verdicts agree and disagree (a disagreement
// here is a miss of the table verdict, listed in the notes). Inputs: edge fans of valence 3-6,
// jittered and twisted grids, pillowed grids and tet splits of Delaunay meshes (cells far from
// cubes), each field written as a field file and read back. Random repaired fields are not in the
// claim: docs/meshability.md says why.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "core/cgal/random_hex_mesh.h"
#include "core/field/field_io.h"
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
  int tested = 0, solved = 0, boundary = 0, nodes = 0;
};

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
    const auto it = node.find(r.vertex);
    const std::string cls = std::string(r.boundary ? "boundary " : "interior ") +
                            (it == node.end() ? "not a node" : node_class_name(it->second->cls));
    const bool agree = (table_verdict.vertex_ok[r.vertex] != 0) == r.passed;
    c.by_class[cls][agree ? 0 : 1]++;
    if (!agree)
      v.note("disagreement: " + what + " " + vert_name(r.vertex) + " (" + cls + "): table " +
             (table_verdict.vertex_ok[r.vertex] ? "meshable" : "not meshable") + ", one-ring " + (r.passed ? "pass" : "fail"));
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
  v.floor(c.nodes, 100, "nodes of the singularity graph");
}
