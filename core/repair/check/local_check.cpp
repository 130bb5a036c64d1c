#include "core/repair/check/local_check.h"

#include <algorithm>
#include <unordered_map>

#include "core/mesh/tet_orientation.h"

namespace hexable {

namespace {

struct LocalClass {
  bool non_meshable = false, zipper = false;
};

// Vertex v checked on its star alone (a ball or half ball, so always a valid tet mesh).
LocalClass star_class(const TetMesh& m, const OctField& f, int v, const SignatureTable& table) {
  const std::span<const int> star = vertex_tets(m, v);
  std::vector<int> tets(star.begin(), star.end());
  std::sort(tets.begin(), tets.end());
  // Vertices and tetrahedra keep their relative order, so that edge orientations (smaller id
  // first), fan starts and every tie broken by id are the same as in the whole mesh.
  std::vector<int> global;
  for (int t : tets) global.insert(global.end(), m.tets[t].begin(), m.tets[t].end());
  std::sort(global.begin(), global.end());
  global.erase(std::unique(global.begin(), global.end()), global.end());
  std::unordered_map<int, int> local;  // mesh vertex -> submesh vertex
  std::vector<Vec3> points;
  for (int x : global) {
    local.emplace(x, static_cast<int>(points.size()));
    points.push_back(m.points[x]);
  }
  std::vector<std::array<int, 4>> cells;
  for (int t : tets) cells.push_back({local[m.tets[t][0]], local[m.tets[t][1]], local[m.tets[t][2]], local[m.tets[t][3]]});
  TetMesh sub = build_tet_mesh_oriented(std::move(points), std::move(cells), nullptr, TetOrientation::kListed);
  OctField sf;
  sf.frames.resize(tets.size());
  sf.matching.assign(sub.num_half_faces(), Oct::identity());
  for (int k = 0; k < sub.num_tets(); ++k) {
    sf.frames[k] = f.frames[tets[k]];
    for (int i = 0; i < 4; ++i)
      if (sub.opposite[half_face(k, i)] >= 0) sf.matching[half_face(k, i)] = f.matching[half_face(tets[k], i)];
  }
  // The tags of the star (build_tet_mesh sized them, feature_tags.h).
  for (int k = 0; k < sub.num_tets(); ++k)
    for (int i = 0; i < 4; ++i) sub.tags.half_face[half_face(k, i)] = m.tags.half_face[half_face(tets[k], i)];
  for (int e = 0; e < sub.num_edges(); ++e)
    sub.tags.edge[e] = m.tags.edge[find_edge(m, global[sub.edges[e][0]], global[sub.edges[e][1]])];
  for (int v = 0; v < sub.num_vertices(); ++v) sub.tags.vertex[v] = m.tags.vertex[global[v]];
  const Meshability r = check_meshability(sub, sf, table);
  LocalClass c;
  c.non_meshable = !r.vertex_ok[local.at(v)];
  for (const FieldNode& n : r.graph.nodes) c.zipper = c.zipper || (n.vertex == local.at(v) && n.cls == NodeClass::zipper);
  return c;
}

}  // namespace

int local_non_meshable_vertices(const TetMesh& m, const OctField& f, const std::vector<int>& vertices,
                                const SignatureTable& table) {
  return local_counts(m, f, vertices, table).non_meshable;
}

LocalCounts local_counts(const TetMesh& m, const OctField& f, const std::vector<int>& vertices,
                         const SignatureTable& table) {
  LocalCounts c;
  for (int v : vertices) {
    const LocalClass k = star_class(m, f, v, table);
    c.non_meshable += k.non_meshable;
    c.zipper += k.non_meshable && k.zipper;
  }
  return c;
}

}  // namespace hexable
