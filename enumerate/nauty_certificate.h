// An isomorphism certificate of a vertex link computed by nauty (McKay-Piperno), independent of
// the orientation-aware code of core/topology/link_code.h: the coloured 1-skeleton of the
// sphere, or of the disc coned from an extra apex vertex (so the disc boundary is marked). A
// simplicial sphere triangulation with >= 4 vertices is 3-connected, hence by Whitney's theorem
// its graph determines it up to reflection: equal certificates mean isomorphic links with
// mirror images identified.
#pragma once
#include <cstdint>
#include <vector>

#include "core/topology/vertex_link.h"

namespace hexable::enumerate {

struct NautyCertificate {
  // The colour class sizes, then the canonically labelled adjacency rows.
  std::vector<std::uint64_t> canonical_graph;
  int num_vertices = 0;
  // Whether some automorphism of the graph reverses the link's orientation: the link is then
  // achiral (isomorphic to its mirror image).
  bool has_reflection = false;
  bool operator==(const NautyCertificate& o) const {
    return num_vertices == o.num_vertices && canonical_graph == o.canonical_graph;
  }
  bool operator<(const NautyCertificate& o) const {
    return num_vertices != o.num_vertices ? num_vertices < o.num_vertices : canonical_graph < o.canonical_graph;
  }
};

// Certificate of an oriented sphere or disc link (as accepted by build_link_rotation);
// hexable::Error otherwise. Uses densenauty with the colour classes {disc interior vertices},
// {disc boundary vertices}, {apex}.
NautyCertificate nauty_certificate(const VertexLink& link);

}  // namespace hexable::enumerate
