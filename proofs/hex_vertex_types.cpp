// Thesis 2.1.3: every vertex of a hex mesh is a sphere (interior) or disc (boundary)
// triangulation, and within the practical bounds it is one of the tabulated types of
// data/vertex_types/. Checked on every vertex of random hex meshes; the note lists which types
// the generators reach.
#include <map>
#include <set>

#include "core/cgal/random_hex_mesh.h"
#include "core/mesh/hex_analysis.h"
#include "core/mesh/vertex_type_bounds.h"
#include "proofs/harness/claim.h"

HEXABLE_CLAIM(hex_vertex_types,
              "Every vertex of 300 random hex meshes whose edges and hexahedra are within the table "
              "bounds is found in the vertex type tables, and no vertex outside them is",
              "thesis 2.1.3", true) {
  const auto table = hexable::VertexTypeTable::load(ctx.data_dir + "/vertex_types");
  hexable::Rng rng(ctx.seed);
  std::map<std::string, long> seen;
  long within = 0, outside = 0;
  for (int s = 0; s < 300; ++s) {
    const std::uint64_t mesh_seed = rng.fork();
    hexable::Rng mesh_rng(mesh_seed);
    const auto r = hexable::random_hex_mesh(mesh_rng);
    const auto a = hexable::analyze_hex_mesh(r.mesh, &table);
    const auto& t = a.topo;
    for (int x = 0; x < t.num_vertices; ++x) {
      if (!t.vertex_used[x]) continue;
      const bool in = !a.nonmanifold[x] && hexable::within_table_bounds(t, x, table);
      v.check(in == (a.vertex_type[x] != nullptr),
              "mesh " + std::to_string(s) + " (seed " + std::to_string(mesh_seed) + ", " + r.recipe + "): v" +
                  std::to_string(x) + (in ? " is within the bounds but not in the tables" : " is outside the bounds but classified"));
      if (a.vertex_type[x]) ++seen[a.vertex_type[x]->id];
      ++(in ? within : outside);
    }
  }
  // Both answers must be exercised: classified vertices, and vertices the bounds exclude.
  v.floor(within, 30000, "vertices within the bounds classified");
  v.floor(outside, 1500, "vertices outside the bounds left unclassified");
  std::string types;
  int chiral = 0;
  for (const auto& [id, n] : seen) {
    types += " " + id + ":" + std::to_string(n);
    chiral += !table.find(id)->achiral();
  }
  v.note(std::to_string(seen.size()) + " types reached (" + std::to_string(chiral) + " chiral):" + types);
}
