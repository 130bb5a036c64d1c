// Fuzz target: the tet mesh readers (byte 0 picks VTK, MEDIT or OVM) and the field built on
// what they read. Either the input is rejected with hexable::Error, or the mesh validates, its
// field (frames and matchings from a VTK file, else identity frames) is consistent, and:
//  - its singularity graph (typed with the tables of data/vertex_types) is well formed: every
//    open arc runs from node to node, and eq. 2.3 sums to exactly 0 whenever it is defined
//    (every node valid and typed, no compound arc; thesis 2.1.4, docs/fields.md);
//  - writing the field file and reading it back gives the same points, tetrahedra, frames and
//    matchings, and the same graph (arcs and nodes).
#include <cstdint>
#include <set>
#include <sstream>
#include <string>

#include "core/field/field_hopf_poincare.h"
#include "core/field/field_io.h"
#include "core/field/singularity_graph.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"

namespace {

using namespace hexable;

void check_graph(const FieldGraph& g) {
  std::set<int> nodes;
  for (const FieldNode& n : g.nodes) nodes.insert(n.vertex);
  for (const SingularArc& a : g.arcs) {
    if (a.closed) continue;
    const auto v = g.vertices(a);
    fuzz::require(nodes.count(v.front()) && nodes.count(v.back()), "an open arc ends at a vertex that is no node");
  }
  if (const auto hp = field_hopf_poincare(g)) fuzz::require(hp->total().is_zero(), "eq. 2.3 of the field is not 0");
}

bool same_graph(const FieldGraph& a, const FieldGraph& b) {
  if (a.arc_edges != b.arc_edges || a.arc_vertices != b.arc_vertices || a.nodes.size() != b.nodes.size()) return false;
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    if (a.nodes[i].vertex != b.nodes[i].vertex || a.nodes[i].cls != b.nodes[i].cls || a.nodes[i].type != b.nodes[i].type)
      return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const SignatureTable table = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");
  if (size < 1) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    FieldFile f;
    switch (data[0] % 3) {
      case 0: f = field_from_vtk(io::read_vtk_legacy(in, "fuzz.vtk"), "fuzz.vtk"); break;
      case 1: f.mesh = tet_mesh_from_medit(io::read_medit(in, "fuzz.mesh"), "fuzz.mesh").mesh; break;
      default: f.mesh = tet_mesh_from_ovm(io::read_ovm(in, "fuzz.ovm"), "fuzz.ovm").mesh; break;
    }
    validate(f.mesh);
    if (f.frames.empty()) f.frames.assign(f.mesh.num_tets(), Quat{1, 0, 0, 0});
    const OctField field = f.field("fuzz");
    validate(f.mesh, field);
    const FieldGraph graph = field_singularity_graph(f.mesh, field, table);
    check_graph(graph);
    std::istringstream again(write_field_vtk(f.mesh, field));
    const FieldFile back = field_from_vtk(io::read_vtk_legacy(again, "again.vtk"), "again.vtk");
    fuzz::require(fuzz::same_reals(back.mesh.points, f.mesh.points) && back.mesh.tets == f.mesh.tets &&
                      fuzz::same_reals(back.frames, field.frames) && back.matching == field.matching,
                  "the field file read back differs from what was written");
    fuzz::require(same_graph(field_singularity_graph(back.mesh, back.field("again"), table), graph),
                  "the graph of the field read back differs");
  } catch (const Error&) {
  }
  return 0;
}
