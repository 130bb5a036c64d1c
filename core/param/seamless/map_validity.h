// Validity of a seamless map as thesis 7.5.1 and 7.6 define it, read from the map alone (the
// per-corner coordinates and the transitions of map_integration.h, the field's edge types),
// not from the optimisation that produced it:
// - locally injective: every tetrahedron positive in the parameter domain, det J_i > min_det
//   with J_i = U_i X_i^-1 from its corners (J of unit scale at the start);
// - conforming: on every interior face the translation read at its three vertices agrees within
//   `tolerance` = conformity * the longest mesh edge (the spread is |(J_j - R_ij J_i) e| for
//   edge vectors e of the face, so the per-unit residual of eq. 7.2, at round-off after the
//   projection, times an edge length); aligned: every boundary and feature face's image lies in
//   a plane u_k = const and every feature-curve edge's image on a line along an axis, within the
//   same tolerance;
// - the field's topology reproduced: about every edge the image angle (the sum over its fan of
//   the image tetrahedra's dihedral angles) is the field's valence * pi/2 within angle_tolerance
//   (image angles of a valid map are multiples of pi/2 up to round-off), so no singular edge's
//   index changes by an integer or half-integer (7.5.1, cf. [GKK+22]); a compound edge has no
//   valence and is always a change.
#pragma once
#include <string>
#include <vector>

#include "core/field/edge_type.h"
#include "core/param/seamless/map_integration.h"

namespace hexable {

struct MapValidityOptions {
  double min_det = 1e-8;
  double conformity = 1e-8;        // relative to the longest edge
  double angle_tolerance = 1e-3;   // radians
};

struct IndexChange {
  int edge = -1;
  bool boundary = false;
  EdgeKind kind = EdgeKind::regular;
  int field_valence = 0;
  double map_quarter_turns = 0;    // the image angle / (pi/2)
};

struct MapValidity {
  bool injective = false, conforming = false, aligned = false, topology_reproduced = false, valid = false;
  int flipped = 0;
  std::vector<int> flipped_tets;   // the first 20
  double min_det = 0;
  double max_spread = 0, max_misalignment = 0, tolerance = 0;
  int worst_face = -1;             // half-face of the largest spread
  int misaligned = 0;              // faces and curve edges off their planes or axes
  int edges_compared = 0, singular_edges_compared = 0;
  std::vector<IndexChange> index_changes;
  std::string failure;             // which test failed, where (empty when valid)
};

MapValidity check_map(const TetMesh& m, const std::vector<EdgeType>& types, const ParamMap& p,
                      const std::vector<FaceTransition>& transitions, const MapValidityOptions& o = {});

}  // namespace hexable
