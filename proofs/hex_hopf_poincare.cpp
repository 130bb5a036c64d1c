// Eq. 2.3 (thesis 2.1.4): on every hex mesh whose vertex links are spheres and discs, the node
// terms and the non-closed arc terms of the singularity graph cancel exactly. Checked over random
// grids, pillowings, tet-to-hex splits of Delaunay meshes and their compositions; eq. 2.4 is
// checked on each boundary component of the same meshes.
#include <algorithm>
#include <map>

#include "core/cgal/random_hex_mesh.h"
#include "core/mesh/hex_analysis.h"
#include "proofs/harness/claim.h"

namespace {
constexpr int kMeshes = 400;
constexpr int kMinSingularMeshes = 250;
}  // namespace

HEXABLE_CLAIM(hex_hopf_poincare,
              "Eq. 2.3 sums to exactly 0 and eq. 2.4 equals the Euler characteristic of every "
              "boundary component, on 400 random hex meshes with manifold vertex links",
              "thesis 2.1.4, eq. 2.3 and eq. 2.4", true) {
  hexable::Rng rng(ctx.seed);
  std::map<int, long> interior_valences;
  long hexes = 0, nodes = 0, open_arcs = 0, closed_arcs = 0, components = 0;
  int largest = 0, pillows = 0, failed_pillows = 0, singular_meshes = 0;
  for (int s = 0; s < kMeshes; ++s) {
    const std::uint64_t mesh_seed = rng.fork();
    hexable::Rng mesh_rng(mesh_seed);
    const auto r = hexable::random_hex_mesh(mesh_rng);
    const std::string name = "mesh " + std::to_string(s) + " (seed " + std::to_string(mesh_seed) + ", " + r.recipe + ")";
    const auto a = hexable::analyze_hex_mesh(r.mesh);
    v.check(a.nonmanifold_vertices.empty(), name + ": the generator made a non-manifold vertex");
    v.check(a.hopf_poincare.total().is_zero(), name + ": eq. 2.3 sums to " + a.hopf_poincare.total().str());
    for (const auto& c : a.quad_hopf_poincare)
      v.check(c.sum == hexable::Rational(c.euler_characteristic),
              name + ": eq. 2.4 on component " + std::to_string(c.component) + " gives " + c.sum.str() +
                  ", Euler characteristic " + std::to_string(c.euler_characteristic));
    for (std::size_t at = r.recipe.find("pillow ("); at != std::string::npos; at = r.recipe.find("pillow (", at + 1)) {
      ++pillows;
      failed_pillows += r.recipe.compare(at, 10, "pillow (0 ") == 0;
    }
    hexes += static_cast<long>(r.mesh.hexes.size());
    largest = std::max(largest, static_cast<int>(r.mesh.hexes.size()));
    nodes += static_cast<long>(a.graph.nodes.size());
    open_arcs += a.graph.num_open_arcs();
    closed_arcs += a.graph.num_closed_arcs();
    components += static_cast<long>(a.quad_hopf_poincare.size());
    bool singular = false;
    for (const auto& [val, n] : a.interior_edge_valence) {
      interior_valences[val] += n;
      singular |= val != 4;
    }
    singular_meshes += singular;
  }
  // Grids alone satisfy eq. 2.3 with corner terms only; the claim is about interior singular
  // edges and nodes, so enough meshes must have them, and every mesh a boundary to check eq. 2.4.
  v.floor(singular_meshes, kMinSingularMeshes, "meshes with an interior singular edge");
  v.floor(components, kMeshes, "boundary components checked by eq. 2.4");
  v.note("400 meshes, " + std::to_string(hexes) + " hexahedra (largest " + std::to_string(largest) + "), " +
         std::to_string(nodes) + " singular nodes, " + std::to_string(open_arcs) + " open and " +
         std::to_string(closed_arcs) + " closed arcs, " + std::to_string(components) + " boundary components");
  v.note(std::to_string(pillows) + " pillowing steps, " + std::to_string(failed_pillows) +
         " of which found no valid cell set in 20 tries and left the mesh as it was");
  std::string hist;
  for (const auto& [val, n] : interior_valences) hist += " " + std::to_string(val) + ":" + std::to_string(n);
  v.note("interior edge valences (valence:count):" + hist);
}
