// Matching the singular edges seen at a vertex with the singular link vertices of a hex-mesh
// vertex type (thesis 2.1.3): the one search shared by chart merging, which derives node
// constraints from a given type (core/merge/problem/typed_nodes.h), and by the field singularity graph,
// which looks up a node's types from what the field shows (core/field/node_type.h).
//
// A link vertex of the type is singular when its valence is not 4 inside the link, not 2 on the
// disc boundary; its index is 4 - valence, resp. 2 - valence, in quarters (eq. 2.1). A match is a
// one-to-one assignment of the type's singular link vertices to the visible edges with
//  - the same index and the same boundary class;
//  - every triangle of the type whose three vertices are singular realised by a positively
//    oriented spherical triangle of the edge directions that contains no other edge direction;
//  - the boundary edges in the same cyclic order around the boundary (the type lists its
//    boundary clockwise about the outward normal, the visible ring is counter-clockwise), and,
//    when the visible sector angles are given, the number of boundary link edges between
//    consecutive boundary singular link vertices equal to the quarter turns of that sector.
#pragma once
#include <string>
#include <vector>

#include "core/topology/vertex_type_list.h"
#include "core/util/vec3.h"

namespace hexable {

struct SingularLinkVertex {
  int x;  // link vertex of the type
  bool boundary;
  int index4;
};
std::vector<SingularLinkVertex> singular_link_vertices(const VertexTypeEntry& t);

// A singular edge at the vertex, as seen from there.
struct VisibleEdge {
  int far;  // its other end: the identity the ring refers to
  bool boundary;
  int index4;
  Vec3 dir;  // unit, from the vertex outward
};

struct VisibleRing {
  std::vector<int> fars;     // far ends of the boundary singular edges, counter-clockwise
  std::vector<int> sectors;  // quarter turns from fars[i] to fars[i + 1]; empty: not checked
  int full_turn = -1;        // quarter turns of the whole boundary when fars is empty; -1: not checked
};

// (boundary, index4) pairs, sorted: a match needs equal keys.
using ClassKey = std::vector<std::pair<bool, int>>;
ClassKey class_key(const std::vector<SingularLinkVertex>& ls);
ClassKey class_key(const std::vector<VisibleEdge>& edges);
// "interior 1/4 x2, boundary -1/4 x1", for messages.
std::string class_string(const ClassKey& key);

class TypeMatcher {
 public:
  TypeMatcher(const VertexTypeEntry& t, const std::vector<SingularLinkVertex>& ls, const std::vector<VisibleEdge>& edges,
              const VisibleRing& ring);
  bool run() { return assign(0); }
  const std::vector<int>& match() const { return match_; }  // per singular link vertex: its edge
  const std::vector<int>& slot() const { return slot_; }    // per link vertex: its singular index, or -1
  bool gave_up() const { return steps_ > kMaxSteps; }

 private:
  bool assign(int i);
  bool triangles_fit(int x) const;
  bool boundary_order_fits() const;
  const Vec3& d(int x) const { return se_[match_[slot_[x]]].dir; }

  const VertexTypeEntry& t_;
  const std::vector<SingularLinkVertex>& ls_;
  const std::vector<VisibleEdge>& se_;
  const VisibleRing& ring_;
  std::vector<int> slot_, match_;
  std::vector<char> used_;
  long steps_ = 0;
  static constexpr long kMaxSteps = 2000000;
};

}  // namespace hexable
