#include "core/field/field_transfer.h"

namespace hexable {

OctField transfer_field(const OctField& f, const TetEdit& edit) {
  const TetMesh& n = edit.mesh;
  OctField g;
  g.frames.resize(n.num_tets());
  for (int t = 0; t < n.num_tets(); ++t) g.frames[t] = f.frames[edit.tet_source[t]];
  g.matching.assign(n.num_half_faces(), Oct::identity());
  for (int h = 0; h < n.num_half_faces(); ++h) {
    const FaceSource s = edit.face_source[h];
    if (n.opposite[h] < 0 || s.half_face < 0) continue;
    g.matching[h] = s.through >= 0 ? f.matching[s.through] * f.matching[s.half_face] : f.matching[s.half_face];
  }
  return g;
}

}  // namespace hexable
