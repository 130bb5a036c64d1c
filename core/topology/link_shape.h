// Whether a vertex link (vertex_link.h) is a sphere or a disc (thesis 2.1.3): interior vertices
// of a hex mesh that is a 3-manifold have sphere links, boundary vertices disc links; anything
// else (a pinched boundary vertex, a non-manifold edge, an inconsistent orientation) is
// `other`. The one decision of a link's shape: the hex mesh analysis (core/mesh/vertex_links.h)
// and the rotation systems of table links (link_rotation.h) both use it.
#pragma once
#include <cstdint>

#include "core/topology/vertex_link.h"

namespace hexable {

enum class LinkShape : std::uint8_t { sphere, disc, other };

// Sphere: connected, closed, every link vertex's triangles form one cycle, Euler characteristic
// 2. Disc: connected, non-empty boundary, every link vertex's triangles form one cycle or one
// path, Euler characteristic 1 (with orientability, one boundary cycle). Two triangles on the
// same side of a directed edge (non-manifold or inconsistently oriented), ids out of range,
// degenerate triangles and unused link vertices give `other`. Any size; never throws.
LinkShape link_shape(const VertexLink& link);

}  // namespace hexable
