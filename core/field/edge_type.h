// Edge types of an octahedral field by holonomy (thesis 4.2, 5.1.1 C3). Interior edge e with
// fan t0, t1, ..., tk (counter-clockwise about its direction a -> b): type(e) = R_k0 ... R_12 R_01
// in the chart of t0. A rotation about a frame axis: admissible, with that axis (oriented along
// a -> b) and index q/4 for q signed quarter turns about it (eq. 5.1); identity: regular, or
// admissible of valence 8, 12, ... (below); otherwise compound. The holonomy knows the valence
// only mod 4 (valence 2 and 6 both give a half turn, 4 and 8 the identity), so the valence is
// chosen as the one of that residue nearest to the accumulated angle: dihedral angle minus the
// twists of the frame about the edge between neighbours (thesis 4.2, p. "To detect edge types
// of high valence"); index = (4 - valence)/4 inside. An identity holonomy has no rotation axis:
// its axis is the frame axis nearest to the edge (the thesis's voting, here in one chart).
// Boundary edges: the outward normal axis of the first tetrahedron, transported along the open
// fan, against the normal axis of the last (eq. 5.2): the rotation between them about the edge
// axis gives the valence mod 4, the angle the valence, index = (2 - valence)/4.
#pragma once
#include <cstdint>
#include <vector>

#include "core/field/oct_field.h"

namespace hexable {

enum class EdgeKind : std::uint8_t { regular, admissible, compound };
const char* edge_kind_name(EdgeKind k);

// 12 bytes: a million-tet field has over a million of these, read at random by the graph.
struct EdgeType {
  EdgeKind kind = EdgeKind::regular;
  bool boundary = false;
  Dir axis = Dir::PosX;      // admissible: frame axis along a -> b in the chart of axis_tet
  Oct holonomy;              // interior: type(e); boundary: matching product along the open fan
  std::int16_t index4 = 0;   // 4 * index (index is a quarter-integer); 0 unless admissible
  std::int16_t valence = 0;  // parametric valence (interior 4, boundary 2 when regular); 0 if compound
  int axis_tet = -1;         // interior: first fan tetrahedron; boundary: last
};

// type(e) starting at fan position `start` (0 .. fan_size-1) of an interior edge.
Oct holonomy(const TetMesh& m, const OctField& f, int e, int start = 0);
// Product of the matchings from fan position `from` to `to` (to >= from), mapping the chart of
// the tetrahedron at `from` to that at `to`.
Oct fan_transport(const TetMesh& m, const OctField& f, int e, int from, int to);

EdgeType edge_type(const TetMesh& m, const OctField& f, int e);
std::vector<EdgeType> edge_types(const TetMesh& m, const OctField& f);  // OpenMP, deterministic
void edge_types(const TetMesh& m, const OctField& f, std::vector<EdgeType>& types);  // into `types`, reusing it

// Geometry helpers shared by the field code (rotations: core/util/rotation.h).
Dir closest_dir(const Vec3& v);
// Angle pieces of the valence computation, shared with the sector code of core/repair/check/:
// the twist of the frame of j about the unit vector u relative to the matched frame of i
// (r_ji the matching from j to i), the interior angle of tetrahedron t at its edge {a, b}, and
// the valence v >= min_valence with v == residue (mod 4) nearest to angle / (pi/2).
double twist(const Quat& qi, const Quat& qj, Oct r_ji, const Vec3& u);
double dihedral(const TetMesh& m, int t, int a, int b);
int nearest_valence(double angle, int residue, int min_valence);
// How the edge types decide a valence from their fast twist sum: the valence
// nearest_valence(base - 2 h, residue, min_valence) that every half twist sum h within
// kFastTwistMargin of `half_sum` gives, or -1 when they do not all give the same one or when
// half_sum lies within the margin of an odd multiple of pi (where the reference's angle may jump
// by 2 pi). The fast sum of a fan of up to 256 steps is within 4.9e-6 of the reference's
// (edge_type.cpp), so a valence returned here is the reference's.
inline constexpr double kFastTwistMargin = 1e-5;
int margin_valence(double base, double half_sum, int residue, int min_valence);
// The quarter turns (0, 1, 2 or -1) about the frame axis `about` that take `from` to `to`, both
// orthogonal to it (boundary edges here, edge and surface sectors).
int quarter_turns(Dir from, Dir to, Dir about);
Vec3 dir_vector(Dir d);

}  // namespace hexable
