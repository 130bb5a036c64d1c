// Orientation-aware canonical code of a vertex link (thesis 2.1.3): two oriented sphere or disc
// triangulations get the same code iff an orientation-preserving isomorphism maps one onto the
// other (MirrorImages::distinct), or any isomorphism (MirrorImages::identified). It is the
// classic planar-map code: label vertices breadth-first from a start dart, reading each
// vertex's neighbours in rotation order, and keep the smallest code over all start darts.
// The code determines the rotation system, hence the triangulation, which is why equal codes
// mean isomorphic links. nauty (enumerate/) certifies the same classes independently.
#pragma once
#include <string>
#include <vector>

#include "core/topology/link_rotation.h"

namespace hexable {

enum class MirrorImages { distinct, identified };

const char* mirror_images_name(MirrorImages m);  // "distinct" / "identified"

// A code is a byte string: per vertex in label order, a boundary marker for disc boundary
// vertices, the labels of its neighbours in rotation order, and a separator.
using LinkCode = std::string;

struct CanonicalLink {
  LinkCode code;
  std::vector<int> new_label;  // new_label[old vertex]: the canonical labelling
  bool mirrored = false;       // the minimum was reached with the orientation reversed
};

// Canonical code and labelling of a link that passed build_link_rotation. Start darts are the
// darts u -> v with the smallest (valence u, valence v) (an isomorphism invariant choice); for a
// disc only boundary darts, so the canonical vertices 0 -> 1 are a boundary edge.
CanonicalLink canonical_link(const LinkRotation& rot, MirrorImages mirror);

// The triangles of `link` renamed by new_label (reversed when `mirrored`), each starting at its
// smallest vertex, sorted: the normal form written to the vertex-type tables.
VertexLink relabel_link(const VertexLink& link, const std::vector<int>& new_label, bool mirrored);

// The same triangles with the opposite orientation.
VertexLink mirror_link(const VertexLink& link);

}  // namespace hexable
