#include "core/mesh/feature_tags.h"

#include "core/util/error.h"

namespace hexable {

void apply_feature_tags(TetMesh& m, const std::vector<TaggedCell>& cells) {
  for (const TaggedCell& c : cells) {
    for (int v : c.vertices)
      if (v < 0 || v >= m.num_vertices())
        throw Error(c.where + ": vertex id " + std::to_string(v) + " out of range");
    switch (c.vertices.size()) {
      case 1:
        m.tags.vertex[c.vertices[0]] = c.tag;
        break;
      case 2: {
        const int e = find_edge(m, c.vertices[0], c.vertices[1]);
        if (e < 0)
          throw Error(c.where + ": feature segment (" + vert_name(c.vertices[0]) + " " +
                      vert_name(c.vertices[1]) + ") is not an edge of the tet mesh");
        m.tags.edge[e] = c.tag;
        break;
      }
      case 3: {
        const int h = find_face(m, c.vertices[0], c.vertices[1], c.vertices[2]);
        if (h < 0)
          throw Error(c.where + ": feature triangle (" + vert_name(c.vertices[0]) + " " +
                      vert_name(c.vertices[1]) + " " + vert_name(c.vertices[2]) +
                      ") is not a face of the tet mesh");
        m.tags.half_face[h] = c.tag;
        if (m.opposite[h] >= 0) m.tags.half_face[m.opposite[h]] = c.tag;
        break;
      }
      default:
        throw Error(c.where + ": a feature cell has " + std::to_string(c.vertices.size()) +
                    " vertices (expected 1, 2 or 3)");
    }
  }
}

std::vector<char> feature_curve_vertices(const TetMesh& m) {
  std::vector<char> on(m.num_vertices(), 0);
  for (int e = 0; e < m.num_edges(); ++e)
    if (on_feature_curve(m, e)) on[m.edges[e][0]] = on[m.edges[e][1]] = 1;
  return on;
}

}  // namespace hexable
