// The map from integrable Jacobians (thesis 7.5.1): per-corner parameter coordinates
// u = J_i (x - x_a) + c_i in tetrahedron i, integrated over a spanning tree of the dual graph
// (breadth first from the lowest tetrahedron of each connected component, whose first vertex
// maps to the origin): across a tree face with shared vertex a, c_j = R_ij u_i(a), so the
// transition u_j = R_ij u_i + t_ij has t_ij = 0 there. On every interior face the translation
// t_ij = u_j - R_ij u_i is then read at each of its three vertices: when the Jacobians satisfy
// eq. 7.2 exactly the three agree (J_j - R_ij J_i vanishes on the face plane), and their spread
// is the map's non-conformity on that face.
#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/field/oct_field.h"

namespace hexable {

struct ParamMap {
  std::vector<std::array<Eigen::Vector3d, 4>> u;  // per tetrahedron, at its vertices in order
  std::vector<char> tree_face;                    // per half-face: 1 if its face is a tree edge
};

ParamMap integrate_map(const TetMesh& m, const OctField& f, const Eigen::VectorXd& x);

struct FaceTransition {
  int half_face = -1;        // the lower half-face of the face
  Eigen::Vector3d t;         // mean over the three vertices
  double spread = 0;         // max distance of a vertex's translation from the mean
};

// One per interior face, in half-face order.
std::vector<FaceTransition> face_transitions(const TetMesh& m, const OctField& f, const ParamMap& p);

}  // namespace hexable
