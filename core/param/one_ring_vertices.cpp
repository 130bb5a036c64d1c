#include "core/param/one_ring_vertices.h"

#include "core/mesh/feature_tags.h"
#include "core/util/error.h"

namespace hexable {

OneRingVertices parse_one_ring_vertices(const std::string& s) {
  if (s == "all") return OneRingVertices::all;
  if (s == "nodes") return OneRingVertices::nodes;
  if (s == "singular") return OneRingVertices::singular;
  throw Error("--vertices: expected all, nodes or singular, got '" + s + "'");
}

std::vector<int> one_ring_vertices(const TetMesh& m, const FieldGraph& g, OneRingVertices which) {
  const int n = m.num_vertices();
  std::vector<char> pick(n, which == OneRingVertices::all);
  if (which == OneRingVertices::nodes)
    for (const FieldNode& node : g.nodes) pick[node.vertex] = 1;
  if (which == OneRingVertices::singular) {
    for (int v = 0; v < n; ++v) pick[v] = m.vertex_boundary[v] || is_feature_point(m, v);
    for (int e = 0; e < m.num_edges(); ++e)
      if (g.types[e].kind != EdgeKind::regular || on_feature_curve(m, e))
        pick[m.edges[e][0]] = pick[m.edges[e][1]] = 1;
    for (int h = 0; h < m.num_half_faces(); ++h)
      if (on_feature_surface(m, h))
        for (int w : m.half_face_vertices(h)) pick[w] = 1;
  }
  std::vector<int> out;
  for (int v = 0; v < n; ++v)
    if (pick[v] && m.vert_offset[v] < m.vert_offset[v + 1]) out.push_back(v);
  return out;
}

}  // namespace hexable
