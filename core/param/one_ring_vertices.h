// Which vertices `hexable check --one-ring` tests (`--vertices`): all, the nodes of the field's
// singularity graph, or the singular and feature vertices -- on a singular edge (any edge not
// regular, valence-8 edges with identity holonomy included), on the boundary, or tagged as or on
// a feature point, curve or surface. The rest are interior vertices whose edges are all regular,
// the vertices the exact shortcut of one_ring.h is made for.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/field/singularity_graph.h"

namespace hexable {

enum class OneRingVertices : std::uint8_t { all, nodes, singular };
OneRingVertices parse_one_ring_vertices(const std::string& s);  // hexable::Error for other words

// Used vertices only (with a non-empty star), in increasing order.
std::vector<int> one_ring_vertices(const TetMesh& m, const FieldGraph& g, OneRingVertices which);

}  // namespace hexable
