// Feature tags of a tet mesh (HexMe, thesis 6.2), read from lower-dimensional cells and
// queried by the repairs of 7.3.3, which must not cross or move features. gmsh writes feature
// points (VTK cell type 1), feature curve segments (3) and feature surface triangles (5)
// alongside the tetrahedra, each with the CAD entity tag as CellEntityIds. Those cells must be
// vertices, edges and boundary faces of the tet mesh.
//
// The contract: the tag arrays of FeatureTags are always sized (build_tet_mesh fills them with
// -1, validate() checks their sizes), and -1 means untagged; an untagged mesh is one whose
// arrays hold only -1.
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

inline bool is_feature_point(const TetMesh& m, int v) { return m.tags.vertex[v] >= 0; }
inline bool on_feature_curve(const TetMesh& m, int e) { return m.tags.edge[e] >= 0; }
inline bool on_feature_surface(const TetMesh& m, int h) { return m.tags.half_face[h] >= 0; }

// Per vertex, 1 where it ends an edge on a feature curve: the vertices at which feature-feature
// and constrained polar sectors can occur (7.3.3, 7.4.1).
std::vector<char> feature_curve_vertices(const TetMesh& m);

}  // namespace hexable
