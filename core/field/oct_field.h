// A discrete octahedral field on a tet mesh (thesis 4.2, 5.1): one unit quaternion per
// tetrahedron (the frame of its chart) and one matching R_ij in Oct per half-face, the map of
// parametric vectors from the chart of tetrahedron i to that of its neighbour j (eq. 4.6:
// v_j = R_ij v_i), with R_ji = R_ij^-1 on the opposite half-face. Frames transform as
// F_j = F_i R_ji (eq. 4.5), so the matching derived from frames is the group element closest
// to F_j^T F_i. Boundary half-faces carry the identity.
#pragma once
#include <string>
#include <vector>

#include "core/group/octahedral.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

struct OctField {
  std::vector<Quat> frames;   // per tetrahedron, unit
  std::vector<Oct> matching;  // per half-face
};

// Checks frames for use: NaN, infinite or zero quaternions are errors naming the tetrahedron;
// non-unit ones are normalised, with one warning naming the first and the count.
void normalise_frames(std::vector<Quat>& frames, std::vector<std::string>* warnings = nullptr);

// The matching closest to F_j^T F_i (thesis 4.2), for the half-face h of tetrahedron i.
Oct derived_matching(const Quat& qi, const Quat& qj);

// Frames (normalised as above, one per tetrahedron or an error) with matchings derived by
// closest(); ties break by the group's id order, and R_ji is set to R_ij^-1 explicitly so the
// field is consistent even at ties.
OctField field_from_frames(const TetMesh& m, std::vector<Quat> frames,
                           std::vector<std::string>* warnings = nullptr);

// Interior faces (each counted once) whose matching is not derived_matching() of their frames:
// where the frames do not tell the field's topology. `first` (if given) gets the lower
// half-face of the first such face, -1 if none.
int frame_disagreements(const TetMesh& m, const OctField& f, int* first = nullptr);

// R_ji == R_ij^-1 on every interior face pair, identity on the boundary, sizes right; throws
// hexable::Error naming the half-face.
void validate(const TetMesh& m, const OctField& f);

// Chart change (gauge transformation): new parametric coordinates v'_i = g_i v_i, so
// F'_i = F_i g_i^-1 and R'_ij = g_j R_ij g_i^-1. The field itself (axes in space) is unchanged.
OctField change_gauge(const TetMesh& m, const OctField& f, const std::vector<Oct>& g);

// Sets R_ij = r on the interior half-face h and R_ji = r^-1 on its opposite, keeping the field
// consistent (the edit every matching repair of 7.3 makes).
inline void set_matching(const TetMesh& m, OctField& f, int h, Oct r) {
  f.matching[h] = r;
  f.matching[m.opposite[h]] = r.inverse();
}

}  // namespace hexable
