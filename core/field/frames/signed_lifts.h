// Quaternion lifts of the matchings with signs chosen by zippering (the double-cover correction of
// thesis 5.1.4): one sign per interior face (its two half-faces carry conjugate lifts), set so
// that the product of the lifts around every interior edge fan is the edge's lifted holonomy
// (frame_constraints.h). Signs are set positive along a spanning forest of the dual graph, then
// each fan with one open sign closes it; signs left open by global cycles are set positive.
// Boundary edges have open fans and impose nothing.
#pragma once
#include <vector>

#include "core/field/frames/frame_constraints.h"
#include "core/group/octahedral.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

std::vector<Quat> signed_lifts(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c);

}  // namespace hexable
