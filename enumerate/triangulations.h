// Exhaustive generation of the vertex links of thesis 2.1.3: simplicial triangulations of the
// sphere (interior hex vertices) and of the closed disc (boundary hex vertices) under valence
// bounds. Each result is one class up to orientation-preserving isomorphism (mirror images are
// separate results), in canonical labelling (core/topology/link_code.h), in no fixed order.
#pragma once
#include <vector>

#include "core/topology/vertex_link.h"

namespace hexable::enumerate {

// A set of allowed valences as a lookup; valences are small (<= kMaxValence).
struct ValenceSet {
  static constexpr int kMaxValence = 31;
  explicit ValenceSet(const std::vector<int>& values);
  bool contains(int v) const { return v >= 0 && v <= kMaxValence && (bits >> v & 1u); }
  int max() const;
  unsigned bits = 0;
};

// Spheres with every degree in `degrees` and at most `max_triangles` triangles. Built vertex by
// vertex along a canonical ordering [de Fraysseix-Pach-Pollack]: every simplicial sphere grows
// from a triangle by adding vertices attached to a path of the current boundary cycle, the last
// vertex coning the whole cycle.
std::vector<VertexLink> sphere_triangulations(const ValenceSet& degrees, int max_triangles);

// Discs with every interior degree in `interior`, every boundary vertex in a number of triangles
// in `boundary`, at most `max_triangles` triangles. Built triangle by triangle along a shelling
// (every triangulated disc is shellable): each step glues a triangle to one boundary edge with a
// new vertex, or to two consecutive boundary edges.
std::vector<VertexLink> disc_triangulations(const ValenceSet& interior, const ValenceSet& boundary,
                                            int max_triangles);

// The same discs by a second, independent construction (used to cross-check the first): vertex
// by vertex along canonical orderings, as for spheres. A disc is a sphere minus the open star
// of one vertex, and a canonical ordering may end with any vertex of the outer face, so every
// disc is reached; its induced prefixes are discs inside it, which the bounds cannot prune.
std::vector<VertexLink> disc_triangulations_by_vertices(const ValenceSet& interior, const ValenceSet& boundary,
                                                        int max_triangles);

}  // namespace hexable::enumerate
