// The two moves of Theorem 1 (thesis 7.2.3) on the sphere link of an
// interior node. Zipping a +1/4 arc is an edge collapse: two link vertices (hex edges) merge
// into one, of valence p + q - 4, and the two triangles between them (quad sectors) disappear.
// Zipping a -1/4 arc is an edge split: a valence-4 link vertex is inserted on a link edge, the
// edge's two opposite vertices gain a triangle each.
#pragma once
#include <optional>
#include <utility>
#include <vector>

#include "core/topology/vertex_link.h"

namespace hexable::enumerate {

// The undirected edges {a, b} (a < b) of an oriented sphere link.
std::vector<std::pair<int, int>> link_edges(const VertexLink& sphere);

// Collapses edge {a, b}; nullopt when the result would not be a simplicial sphere with at least
// 4 vertices (the link condition: a and b have exactly two common neighbours).
std::optional<VertexLink> collapse_edge(const VertexLink& sphere, int a, int b);

// Splits edge {a, b} with a new vertex (numbered last).
VertexLink split_edge(const VertexLink& sphere, int a, int b);

}  // namespace hexable::enumerate
