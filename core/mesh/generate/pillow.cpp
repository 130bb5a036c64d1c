#include "core/mesh/generate/pillow.h"

#include <algorithm>
#include <numeric>

#include "core/mesh/vertex_links.h"
#include "core/util/error.h"
#include "core/util/union_find.h"

namespace hexable {

namespace {

int corner_of(const std::array<int, 8>& hex, int v) {
  return static_cast<int>(std::find(hex.begin(), hex.end(), v) - hex.begin());
}

// The manifold rule of the hex analysis (docs/hexmesh.md): every link a sphere or a disc, and none
// glued across a corner that two different quads share.
bool manifold_links(const HexMesh& mesh, const HexTopology& t) {
  if (!misglued_link_vertices(t).empty()) return false;
  VertexLink link;
  for (int v = 0; v < t.num_vertices; ++v) {
    if (!t.vertex_used[v]) continue;
    vertex_link(mesh, t, v, link);
    if (link_shape(link) != (t.vertex_boundary[v] ? LinkShape::disc : LinkShape::sphere)) return false;
  }
  return true;
}

}  // namespace

HexMesh pillow(const HexMesh& mesh, const std::vector<int>& cells) {
  const HexTopology t = build_topology(mesh);
  const int nh = static_cast<int>(mesh.hexes.size());
  std::vector<char> in_s(nh, 0);
  for (const int h : cells) {
    if (h < 0 || h >= nh) throw Error("pillow: h" + std::to_string(h) + " is not a cell of the mesh");
    in_s[h] = 1;
  }
  // Corners (h, c) of S cells, joined across quads interior to S: one group per copy.
  std::vector<int> parent(8 * static_cast<std::size_t>(nh));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> on_surface(parent.size(), 0);
  for (int q = 0; q < t.num_quads(); ++q) {
    const int a = t.quad_hexes[q][0], b = t.quad_hexes[q][1];
    const bool sa = in_s[a], sb = b >= 0 && in_s[b];
    if (sa && sb) {
      for (const int v : t.quad_vertices[q])
        parent[find_root(parent, 8 * a + corner_of(mesh.hexes[a], v))] = find_root(parent, 8 * b + corner_of(mesh.hexes[b], v));
    } else if (sa || sb) {
      const int h = sa ? a : b;
      for (const int v : t.quad_vertices[q]) on_surface[8 * h + corner_of(mesh.hexes[h], v)] = 1;
    }
  }
  std::vector<char> group_on_surface(parent.size(), 0);
  for (int h = 0; h < nh; ++h)
    if (in_s[h])
      for (int c = 0; c < 8; ++c)
        if (on_surface[8 * h + c]) group_on_surface[find_root(parent, 8 * h + c)] = 1;
  // Each copy moves towards the mean centroid of the S cells of its group (an inward direction
  // of S at the vertex, the same for every cell that shares the copy).
  std::vector<std::array<double, 4>> toward(parent.size(), {0, 0, 0, 0});
  for (int h = 0; h < nh; ++h) {
    if (!in_s[h]) continue;
    std::array<double, 3> centre{};
    for (const int v : mesh.hexes[h])
      for (int k = 0; k < 3; ++k) centre[k] += mesh.points[v][k] / 8;
    for (int c = 0; c < 8; ++c) {
      auto& acc = toward[find_root(parent, 8 * h + c)];
      for (int k = 0; k < 3; ++k) acc[k] += centre[k];
      acc[3] += 1;
    }
  }
  HexMesh out = mesh;
  std::vector<int> copy_of(parent.size(), -1);
  for (int h = 0; h < nh; ++h) {
    if (!in_s[h]) continue;
    for (int c = 0; c < 8; ++c) {
      const int r = find_root(parent, 8 * h + c);
      if (!group_on_surface[r]) continue;
      if (copy_of[r] < 0) {
        const auto& p = mesh.points[mesh.hexes[h][c]];
        const auto& acc = toward[r];
        copy_of[r] = static_cast<int>(out.points.size());
        out.points.push_back({p[0] + kPillowShrink * (acc[0] / acc[3] - p[0]), p[1] + kPillowShrink * (acc[1] / acc[3] - p[1]),
                              p[2] + kPillowShrink * (acc[2] / acc[3] - p[2])});
      }
      out.hexes[h][c] = copy_of[r];
    }
  }
  // One new cell per surface quad of S: its face (pointing out of S) on the old vertices, the
  // copies below it, so that the bottom 0-1-2-3 faces the top 4-5-6-7 (VTK orientation).
  for (int h = 0; h < nh; ++h) {
    if (!in_s[h]) continue;
    for (int f = 0; f < 6; ++f) {
      const int q = t.hex_quads[h][f];
      const int other = t.quad_hexes[q][0] == h ? t.quad_hexes[q][1] : t.quad_hexes[q][0];
      if (other >= 0 && in_s[other]) continue;
      std::array<int, 8> cell{};
      for (int i = 0; i < 4; ++i) {
        const int c = hex_local::kFaces[f][i];
        cell[i] = out.hexes[h][c];
        cell[i + 4] = mesh.hexes[h][c];
      }
      out.hexes.push_back(cell);
    }
  }
  return out;
}

std::vector<int> pillowable_closure(const HexMesh& mesh, const HexTopology& t, std::vector<int> cells) {
  const int nh = static_cast<int>(mesh.hexes.size());
  std::vector<char> in_s(nh, 0);
  for (const int h : cells) in_s[h] = 1;
  // The two faces of each local edge.
  int edge_faces[12][2];
  for (int k = 0; k < 12; ++k)
    for (int f = 0, n = 0; f < 6; ++f) {
      int hits = 0;
      for (const int c : hex_local::kFaces[f]) hits += c == hex_local::kEdges[k][0] || c == hex_local::kEdges[k][1];
      if (hits == 2) edge_faces[k][n++] = f;
    }
  const auto outside_s = [&](int h, int f) {
    const int q = t.hex_quads[h][f];
    const int other = t.quad_hexes[q][0] == h ? t.quad_hexes[q][1] : t.quad_hexes[q][0];
    return other < 0 || !in_s[other];
  };
  std::vector<int> star, parent;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<char> touched(t.num_vertices, 0);
    for (int h = 0; h < nh; ++h)
      if (in_s[h])
        for (const int v : mesh.hexes[h]) touched[v] = 1;
    const auto add_all = [&](const std::vector<int>& hexes) {
      for (const int h : hexes)
        if (!in_s[h]) in_s[h] = 1, changed = true;
    };
    // Around an edge, the S cells are one contiguous fan iff at most two of their faces at the
    // edge separate them from the rest (or from the outside).
    for (int e = 0; e < t.num_edges(); ++e) {
      const int a = t.edge_vertices[e][0], b = t.edge_vertices[e][1];
      if (!touched[a] || !touched[b]) continue;
      star.clear();
      int cuts = 0;
      for (int i = t.vertex_hex_offsets[a]; i < t.vertex_hex_offsets[a + 1]; ++i) {
        const int h = t.vertex_hexes[i];
        const auto& hex = mesh.hexes[h];
        const int k = static_cast<int>(std::find(t.hex_edges[h].begin(), t.hex_edges[h].end(), e) - t.hex_edges[h].begin());
        if (k == 12 || std::find(hex.begin(), hex.end(), b) == hex.end()) continue;
        star.push_back(h);
        if (in_s[h]) cuts += outside_s(h, edge_faces[k][0]) + outside_s(h, edge_faces[k][1]);
      }
      if (cuts > 2) add_all(star);
    }
    // Around a vertex, the S cells must form one group joined across quads inside S.
    for (int v = 0; v < t.num_vertices; ++v) {
      if (!touched[v]) continue;
      star.assign(t.vertex_hexes.begin() + t.vertex_hex_offsets[v], t.vertex_hexes.begin() + t.vertex_hex_offsets[v + 1]);
      parent.resize(star.size());
      std::iota(parent.begin(), parent.end(), 0);
      int groups = 0;
      for (std::size_t i = 0; i < star.size(); ++i) groups += in_s[star[i]];
      for (std::size_t i = 0; i < star.size(); ++i) {
        if (!in_s[star[i]]) continue;
        for (const int q : t.hex_quads[star[i]]) {
          const int other = t.quad_hexes[q][0] == star[i] ? t.quad_hexes[q][1] : t.quad_hexes[q][0];
          const auto j = std::find(star.begin(), star.end(), other) - star.begin();
          if (other < 0 || !in_s[other] || j == static_cast<long>(star.size()) ||
              std::find(t.quad_vertices[q].begin(), t.quad_vertices[q].end(), v) == t.quad_vertices[q].end())
            continue;
          const int ri = find_root(parent, static_cast<int>(i)), rj = find_root(parent, static_cast<int>(j));
          if (ri != rj) parent[ri] = rj, --groups;
        }
      }
      if (groups > 1) add_all(star);
    }
  }
  cells.clear();
  for (int h = 0; h < nh; ++h)
    if (in_s[h]) cells.push_back(h);
  return cells;
}

std::vector<int> random_connected_cells(const HexMesh& mesh, const HexTopology& t, Rng& rng, int size) {
  const int nh = static_cast<int>(mesh.hexes.size());
  std::vector<char> in_s(nh, 0);
  std::vector<int> cells, frontier{rng.below(nh)};
  while (!frontier.empty() && static_cast<int>(cells.size()) < size) {
    const int pick = rng.below(static_cast<int>(frontier.size()));
    const int h = frontier[pick];
    frontier[pick] = frontier.back();
    frontier.pop_back();
    if (in_s[h]) continue;
    in_s[h] = 1;
    cells.push_back(h);
    for (const int q : t.hex_quads[h])
      for (const int n : t.quad_hexes[q])
        if (n >= 0 && !in_s[n]) frontier.push_back(n);
  }
  std::sort(cells.begin(), cells.end());
  return cells;
}

HexMesh random_pillow(const HexMesh& mesh, Rng& rng, int max_size) {
  const HexTopology t = build_topology(mesh);
  for (int attempt = 0; attempt < 20; ++attempt) {
    const auto cells = pillowable_closure(mesh, t, random_connected_cells(mesh, t, rng, 1 + rng.below(max_size)));
    HexMesh out = pillow(mesh, cells);
    try {
      if (manifold_links(out, validate(out))) return out;
    } catch (const Error&) {
      // A set too thin somewhere for one sheet; draw another.
    }
  }
  return mesh;
}

}  // namespace hexable
