// Feature tags of a tet mesh from lower-dimensional cells (HexMe, thesis 6.2): gmsh writes
// feature points (VTK cell type 1), feature curve segments (3) and feature surface triangles
// (5) alongside the tetrahedra, each with the CAD entity tag as CellEntityIds. Those cells
// must be vertices, edges and boundary faces of the tet mesh.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace hexable {

struct TaggedCell {
  std::vector<int> vertices;  // 1, 2 or 3 vertex ids
  int tag = -1;
  std::string where;          // for messages, e.g. "f.vtk: cell 17"
};

// Sets m.tags from the cells. Errors name the cell: a segment that is not a mesh edge, a
// triangle that is not a face, ids out of range. Interior feature surfaces (box-embedded HexMe
// meshes) tag both half-faces. A later cell overrides an earlier one's tag.
void apply_feature_tags(TetMesh& m, const std::vector<TaggedCell>& cells);

}  // namespace hexable
