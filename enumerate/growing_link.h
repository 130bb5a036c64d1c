// A partial link while enumerating (enumerate/triangulations.h): an oriented disc with its
// boundary cycle and the triangle count at each vertex, deduplicated by canonical code.
#pragma once
#include <unordered_map>
#include <vector>

#include "core/topology/link_code.h"
#include "core/topology/vertex_link.h"

namespace hexable::enumerate {

struct GrowingLink {
  VertexLink link;
  std::vector<int> boundary;  // boundary cycle; boundary[i] -> boundary[i+1] is a triangle edge
  std::vector<int> count;     // triangles at each vertex
};

// Canonical code of an oriented sphere or disc with mirror images distinct; the canonical
// relabelling is stored in `canonical` when given.
LinkCode oriented_code(const VertexLink& link, VertexLink* canonical = nullptr);

// One representative per canonical code.
using LinkLevel = std::unordered_map<LinkCode, GrowingLink>;

// Where every generator starts: the single triangle (0, 1, 2).
LinkLevel single_triangle_level();

}  // namespace hexable::enumerate
