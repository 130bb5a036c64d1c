// The cone-bounded dual-path search of singular node decomposition (thesis 7.3.3 "Detaching
// singular arcs" and "Detaching zipper nodes", Theorem 2, Fig. 7.9). From a singular edge e0 at
// vertex v, a breadth-first search walks the star of v through faces containing v (dual edges),
// carrying the matching product R_P from the chart c0 of e0's first fan tetrahedron. A step from
// chart c_i through face f_ij is allowed only when the angle between the outward normal of f_ij
// and the search direction F_i(u_i) (the search axis transported to c_i) is below `max_angle_deg`
// (100 in the thesis): the cone that keeps R_P from winding around a singularity (no rotations by
// multiples of 2 pi). The search stops at star tetrahedra holding a partner edge e1 at v:
//  - continuation (detaching an arc): e1 of the same index whose outward axis, brought to c0 by
//    R_P, is opposite to e0's -- the arc A1 = e0 + e1 passes straight through v. The search axis
//    is that continuation direction;
//  - zipper (detaching a zipper node): e1 of the opposite index +-1/4 leaving v along the same
//    axis as e0 -- the parabolic sector of a zipper. The search axis is e0's outward axis. (The
//    thesis's "beta >= 45 degrees" for this search is garbled in the text; the same cone is used.)
// The strip of tetrahedra P is turned into the two candidate disks D of the thesis: its link
// triangles bound a loop in the link of v through the far ends a of e0 and b of e1, whose two
// halves a ... b each give a fan of triangles (v, w_i, w_i+1) -- the surfaces of P inside the
// one-ring that e0 and e1 cut apart.
#pragma once
#include <vector>

#include "core/field/edge_type.h"

namespace hexable {

enum class PartnerKind { continuation, zipper };

struct PartnerPath {
  int partner = -1;                     // e1
  std::vector<int> tets;                // P: c0 ... ck, face-adjacent star tetrahedra of v
  std::vector<std::vector<int>> disks;  // up to two disks bounded by e0, e1 and a link path
  std::vector<std::vector<int>> paths;  // the link paths a ... b of those disks
};

// The outward frame axis at v of admissible edge e (interior, v one of its ends) in the chart of
// tetrahedron t of its fan.
Dir outward_axis_in(const TetMesh& m, const OctField& f, const EdgeType& type, int e, int v, int t);

// Partner edges of e0 at v found by the search, nearest first (one path each). Partners are
// interior admissible edges off feature curves; faces tagged as features are not crossed.
std::vector<PartnerPath> find_partners(const TetMesh& m, const OctField& f, int v, int e0, PartnerKind kind,
                                       double max_angle_deg = 100.0);

}  // namespace hexable
