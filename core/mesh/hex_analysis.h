// Everything `hexable hexmesh` reports about a hex mesh (thesis 2.1): connectivity, edge
// valence histograms, vertex links and their shapes, the singularity graph, eq. 2.3 and eq. 2.4.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/mesh/hex_mesh.h"
#include "core/mesh/hopf_poincare.h"
#include "core/mesh/singularity_graph.h"
#include "core/mesh/vertex_links.h"

namespace hexable {

struct HexAnalysis {
  HexTopology topo;
  std::map<int, int> interior_edge_valence, boundary_edge_valence;  // valence -> edge count
  std::vector<LinkShape> link_shapes;     // per vertex (unused vertices: other)
  std::vector<char> nonmanifold;          // per used vertex: link neither sphere nor disc
  std::vector<int> nonmanifold_vertices;  // their ids, ascending
  SingularityGraph graph;
  HexHopfPoincare hopf_poincare;
  std::vector<QuadHopfPoincare> quad_hopf_poincare;
};

// Throws hexable::Error (via build_topology) for invalid meshes.
HexAnalysis analyze_hex_mesh(const HexMesh& mesh);
// Everything but `topo`, from a topology already built for `mesh` (no copy of it): for callers
// that keep the topology themselves, and for the benchmark.
void analyze_topology(const HexMesh& mesh, const HexTopology& topo, HexAnalysis& out);

}  // namespace hexable
