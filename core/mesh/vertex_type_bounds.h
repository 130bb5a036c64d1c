// Whether a hex-mesh vertex lies within the bounds its vertex-type table was enumerated under
// (thesis 2.1.3): an interior vertex whose edges all have a valence in the interior table's set
// ({3, 4, 5}); a boundary vertex whose interior edges have a valence in that set, whose boundary
// edges have one in the boundary set ({1, 2, 3, 4}), with at most max_hexahedra (8) hexahedra.
// Every such vertex with a manifold link must be found in the tables.
#pragma once
#include "core/mesh/hex_mesh.h"
#include "core/topology/vertex_type_table.h"

namespace hexable {

bool within_table_bounds(const HexTopology& topo, int v, const VertexTypeTable& table);

}  // namespace hexable
