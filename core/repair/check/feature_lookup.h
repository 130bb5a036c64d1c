// Feature tag queries for the repairs of thesis 7.3.3, which must not cross or move features:
// whether an edge lies on a feature curve or a half-face on a feature surface, for meshes with or
// without tags (an untagged mesh has empty tag arrays, core/mesh/tet_mesh.h).
#pragma once
#include "core/mesh/tet_mesh.h"

namespace hexable {

inline bool on_feature_curve(const TetMesh& m, int e) { return !m.tags.edge.empty() && m.tags.edge[e] >= 0; }
inline bool on_feature_surface(const TetMesh& m, int h) {
  return !m.tags.half_face.empty() && m.tags.half_face[h] >= 0;
}

}  // namespace hexable
