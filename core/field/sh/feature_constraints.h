// Alignment constraints of a smooth field from the boundary and the feature tags ([RSL16];
// thesis 5.1.4 for frames with alignment constraints, 6.2 for HexMe tags). Feature triangles are
// every boundary face and every tagged interior face (box-embedded HexMe meshes), so a mesh
// without tags is treated as all boundary = feature surface. Creases are decided by geometry,
// not by curve tags: an edge is a crease when two of its feature triangles' normal lines differ
// by more than `crease_deg`; tagged curve segments that are not creases are the seams of
// periodic CAD surfaces (data/hexme/README.md) and constrain nothing.
// Per vertex, its feature triangles fall into sectors joined across non-crease edges:
//  - one sector: an axis along the area-weighted sector normal (one free angle);
//  - two sectors: an axis along the crease tangent n1 x n2 (one free angle);
//  - three or more (a corner): a full frame, axes from the most orthogonal pair of sector
//    normals by Gram-Schmidt. A corner is contradictory when a sector normal lies more than
//    `contradiction_deg` from every axis of that frame; it keeps the frame and is counted.
// docs/sh_frames.md has the rules with their reasons.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/group/octahedral.h"
#include "core/mesh/tet_mesh.h"

namespace hexable::sh {

enum class ConstraintKind : std::uint8_t { free, normal, tangent, corner };
const char* constraint_kind_name(ConstraintKind k);

struct VertexConstraint {
  ConstraintKind kind = ConstraintKind::free;
  Vec3 axis = {0, 0, 1};  // normal or tangent: the unit direction one frame axis must follow
  Quat frame = {1, 0, 0, 0};  // corner: the fixed frame
};

struct FeatureConstraints {
  std::vector<VertexConstraint> vertex;
  std::vector<int> feature_faces;  // one half-face per feature triangle (interior: the smaller id)
  std::vector<char> crease;        // per edge
  std::array<int, 4> count{};      // vertices per ConstraintKind
  int contradictory_corners = 0;
  int crease_edges = 0;
  int curve_edges = 0;   // tagged curve segments
  int seam_edges = 0;    // tagged curve segments that are not creases
  bool untagged = false;  // no surface tag at all: only the boundary is a feature surface
};

struct ConstraintOptions {
  double crease_deg = 30;
  double contradiction_deg = 10;
};

// Throws hexable::Error naming the element for non-finite points or degenerate feature
// triangles.
FeatureConstraints feature_constraints(const TetMesh& m, const ConstraintOptions& o = {});

// A tetrahedron's feature half-faces (boundary or tagged), in local order.
std::vector<int> feature_half_faces(const TetMesh& m, int t);
bool is_feature_half_face(const TetMesh& m, int h);

}  // namespace hexable::sh
