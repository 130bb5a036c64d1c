// Everything `hexable hexmesh` reports about a hex mesh (thesis 2.1): connectivity, edge
// valence histograms, vertex links and their shapes, the singularity graph, eq. 2.3 and eq. 2.4.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/hex_mesh.h"
#include "core/mesh/hopf_poincare.h"
#include "core/mesh/hex_singularity_graph.h"
#include "core/mesh/vertex_links.h"
#include "core/topology/vertex_type_table.h"

namespace hexable {

// Vertex-type counts by table id (only ids that occur), plus the used vertices outside the
// tables: links beyond the bounds and non-manifold vertices.
struct VertexTypeCounts {
  std::map<std::string, int> by_type;
  int outside = 0;
};

struct HexAnalysis {
  HexTopology topo;
  std::map<int, int> interior_edge_valence, boundary_edge_valence;  // valence -> edge count
  std::vector<LinkShape> link_shapes;    // per vertex (unused vertices: other)
  std::vector<char> nonmanifold;          // per used vertex: link neither sphere nor disc, or misglued (vertex_links.h)
  std::vector<int> nonmanifold_vertices;  // their ids, ascending
  SingularityGraph graph;
  HexHopfPoincare hopf_poincare;
  std::vector<QuadHopfPoincare> quad_hopf_poincare;
  // With a table: each used vertex's type (nullptr outside the tables or unused), and counts.
  std::vector<const VertexTypeEntry*> vertex_type;
  std::optional<VertexTypeCounts> vertex_types;
};

// Throws hexable::Error (via build_topology) for invalid meshes. With `table`, every manifold
// vertex link (thesis 2.1.3) is also looked up in it.
HexAnalysis analyze_hex_mesh(const HexMesh& mesh, const VertexTypeTable* table = nullptr);
// Everything but `topo`, from a topology already built for `mesh` (no copy of it): for callers
// that keep the topology themselves, and for the benchmark.
void analyze_topology(const HexMesh& mesh, const HexTopology& topo, const VertexTypeTable* table, HexAnalysis& out);

}  // namespace hexable
