// An octahedral field carried across a mesh edit of core/mesh/tet_edit.h (edge splits, edge
// collapses, 3-2 flips; thesis 7.3.2, 7.4.1-7.4.2): each new tetrahedron keeps the frame of the
// old one it lies in (TetEdit::tet_source), each new half-face the matching of the old half-face
// it comes from, composed through a deleted tetrahedron across a merged face
// (TetEdit::face_source); new inner faces get the identity. What each edit keeps of the
// singularity graph is said with the edit (core/repair/edits/edge_collapse.h).
#pragma once
#include "core/field/oct_field.h"
#include "core/mesh/tet_edit.h"

namespace hexable {

// The field on the edited mesh (frames by tet_source, matchings by face_source).
OctField transfer_field(const OctField& f, const TetEdit& edit);

}  // namespace hexable
