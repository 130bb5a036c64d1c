// Pictures of vertex types (thesis Fig. 2.5/2.6): a planar straight-line drawing of the link
// by Tutte's barycentric embedding. A disc's boundary is fixed on a circle; a sphere is cut
// open at the triangle that crowds the drawing least, which becomes the outer face. Link vertices are coloured by valence
// (interior 3 green, 5 blue as in Fig. 2.5); disc boundary vertices are drawn as squares.
#pragma once
#include <string>

#include "core/topology/vertex_type_list.h"

namespace hexable::enumerate {

// One self-contained SVG for the entry, its caption (id, signature, hexahedra) underneath.
std::string vertex_type_svg(const VertexTypeEntry& entry, VertexKind kind);

// docs/vertex_types/README.md: the gallery of both tables, linking <id>.svg.
std::string vertex_type_gallery(const VertexTypeList& interior, const VertexTypeList& boundary);

}  // namespace hexable::enumerate
