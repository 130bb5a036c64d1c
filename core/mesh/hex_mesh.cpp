#include "core/mesh/hex_mesh.h"

#include <algorithm>

#include "core/util/error.h"

namespace hexable {

namespace {

using hex_local::kCornerNeighbors;
using hex_local::kEdges;
using hex_local::kFaces;

std::string hex_name(int h) { return "h" + std::to_string(h); }
std::string vertex_name(int v) { return "v" + std::to_string(v); }

// kEdgeOf[a][b]: the local edge joining corners a and b, or -1.
struct LocalEdgeTable {
  int of[8][8];
  LocalEdgeTable() {
    for (auto& row : of) std::fill(std::begin(row), std::end(row), -1);
    for (int k = 0; k < 12; ++k) of[kEdges[k][0]][kEdges[k][1]] = of[kEdges[k][1]][kEdges[k][0]] = k;
  }
};
const LocalEdgeTable kEdgeOf;

int corner_of(const std::array<int, 8>& hex, int v) {
  for (int c = 0; c < 8; ++c)
    if (hex[c] == v) return c;
  return -1;
}

void check_elements(const HexMesh& mesh) {
  if (mesh.hexes.empty()) throw Error("the mesh has no hexahedra");
  const int n = static_cast<int>(mesh.points.size());
  for (int h = 0; h < static_cast<int>(mesh.hexes.size()); ++h) {
    const auto& hex = mesh.hexes[h];
    for (int c = 0; c < 8; ++c) {
      if (hex[c] < 0 || hex[c] >= n)
        throw Error(hex_name(h) + ": vertex id " + std::to_string(hex[c]) + " is out of range 0.." +
                    std::to_string(n - 1));
      for (int d = 0; d < c; ++d)
        if (hex[d] == hex[c]) throw Error(hex_name(h) + ": vertex " + vertex_name(hex[c]) + " repeats (degenerate hexahedron)");
    }
  }
}

void build_vertex_hexes(const HexMesh& mesh, HexTopology& t) {
  t.vertex_hex_offsets.assign(t.num_vertices + 1, 0);
  for (const auto& hex : mesh.hexes)
    for (const int v : hex) ++t.vertex_hex_offsets[v + 1];
  for (int v = 0; v < t.num_vertices; ++v) t.vertex_hex_offsets[v + 1] += t.vertex_hex_offsets[v];
  t.vertex_hexes.resize(t.vertex_hex_offsets.back());
  std::vector<int> fill(t.vertex_hex_offsets.begin(), t.vertex_hex_offsets.end() - 1);
  for (int h = 0; h < static_cast<int>(mesh.hexes.size()); ++h)
    for (const int v : mesh.hexes[h]) t.vertex_hexes[fill[v]++] = h;  // sorted by h
  t.vertex_used.assign(t.num_vertices, 0);
  for (int v = 0; v < t.num_vertices; ++v) {
    t.vertex_used[v] = t.hex_valence(v) > 0;
    if (!t.vertex_used[v]) t.unused_vertices.push_back(v);
  }
}

// The face of `hex` with the vertex set of `face`, or -1.
int matching_face(const std::array<int, 8>& hex, const std::array<int, 4>& face) {
  for (int f = 0; f < 6; ++f) {
    int found = 0;
    for (const int c : kFaces[f]) found += std::count(face.begin(), face.end(), hex[c]) > 0;
    if (found == 4) return f;
  }
  return -1;
}

// Whether face b (as a cyclic sequence) is face a reversed.
bool opposite_orientation(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  const int s = static_cast<int>(std::find(b.begin(), b.end(), a[0]) - b.begin());
  return b[(s + 3) % 4] == a[1];
}

std::string quad_name(const std::array<int, 4>& q) {
  return "quad (" + vertex_name(q[0]) + " " + vertex_name(q[1]) + " " + vertex_name(q[2]) + " " +
         vertex_name(q[3]) + ")";
}

void build_quads(const HexMesh& mesh, HexTopology& t) {
  const int nh = static_cast<int>(mesh.hexes.size());
  t.hex_quads.assign(nh, {-1, -1, -1, -1, -1, -1});
  // About 3 quads per hexahedron plus the boundary; reserving avoids regrowing huge arrays.
  t.quad_vertices.reserve(3 * static_cast<std::size_t>(nh) + nh / 2);
  t.quad_hexes.reserve(3 * static_cast<std::size_t>(nh) + nh / 2);
  std::vector<int> shared;
  for (int h = 0; h < nh; ++h) {
    const auto& hex = mesh.hexes[h];
    for (int f = 0; f < 6; ++f) {
      if (t.hex_quads[h][f] >= 0) continue;
      const std::array<int, 4> q{hex[kFaces[f][0]], hex[kFaces[f][1]], hex[kFaces[f][2]], hex[kFaces[f][3]]};
      // Hexahedra holding the quad hold its diagonal q0-q2: intersect those two vertex stars.
      const int* a = t.vertex_hexes.data() + t.vertex_hex_offsets[q[0]];
      const int* a_end = t.vertex_hexes.data() + t.vertex_hex_offsets[q[0] + 1];
      const int* b = t.vertex_hexes.data() + t.vertex_hex_offsets[q[2]];
      const int* b_end = t.vertex_hexes.data() + t.vertex_hex_offsets[q[2] + 1];
      shared.clear();
      std::set_intersection(a, a_end, b, b_end, std::back_inserter(shared));
      const int quad = t.num_quads();
      t.quad_vertices.push_back(q);
      t.quad_hexes.push_back({h, -1});
      t.hex_quads[h][f] = quad;
      for (const int h2 : shared) {
        if (h2 == h) continue;
        const int f2 = matching_face(mesh.hexes[h2], q);
        if (f2 < 0) continue;
        if (t.quad_hexes[quad][1] >= 0)
          throw Error(quad_name(q) + " is in more than two hexahedra: " + hex_name(h) + ", " +
                      hex_name(t.quad_hexes[quad][1]) + ", " + hex_name(h2));
        const auto& hex2 = mesh.hexes[h2];
        const std::array<int, 4> q2{hex2[kFaces[f2][0]], hex2[kFaces[f2][1]], hex2[kFaces[f2][2]], hex2[kFaces[f2][3]]};
        if (!opposite_orientation(q, q2))
          throw Error(quad_name(q) + ": " + hex_name(h) + " and " + hex_name(h2) +
                      " use it with the same orientation (inconsistently oriented hexahedra)");
        t.quad_hexes[quad][1] = h2;
        t.hex_quads[h2][f2] = quad;
      }
    }
  }
}

void build_edges(const HexMesh& mesh, HexTopology& t) {
  const int nh = static_cast<int>(mesh.hexes.size());
  t.hex_edges.assign(nh, {});
  t.edge_vertices.reserve(3 * static_cast<std::size_t>(t.num_vertices) + nh / 2);
  t.edge_valence.reserve(3 * static_cast<std::size_t>(t.num_vertices) + nh / 2);
  std::vector<std::pair<int, int>> out;  // (other vertex, hex) for edges from v to a larger id
  for (int v = 0; v < t.num_vertices; ++v) {
    out.clear();
    for (int i = t.vertex_hex_offsets[v]; i < t.vertex_hex_offsets[v + 1]; ++i) {
      const int h = t.vertex_hexes[i];
      const int c = corner_of(mesh.hexes[h], v);
      for (const int n : kCornerNeighbors[c])
        if (mesh.hexes[h][n] > v) out.emplace_back(mesh.hexes[h][n], h);
    }
    std::sort(out.begin(), out.end());
    for (std::size_t i = 0; i < out.size();) {
      const int w = out[i].first, e = t.num_edges();
      t.edge_vertices.push_back({v, w});
      int valence = 0;
      for (; i < out.size() && out[i].first == w; ++i, ++valence) {
        const auto& hex = mesh.hexes[out[i].second];
        t.hex_edges[out[i].second][kEdgeOf.of[corner_of(hex, v)][corner_of(hex, w)]] = e;
      }
      t.edge_valence.push_back(valence);
    }
  }
  t.vertex_edge_offsets.assign(t.num_vertices + 1, 0);
  for (const auto& e : t.edge_vertices) ++t.vertex_edge_offsets[e[0] + 1], ++t.vertex_edge_offsets[e[1] + 1];
  for (int v = 0; v < t.num_vertices; ++v) t.vertex_edge_offsets[v + 1] += t.vertex_edge_offsets[v];
  t.vertex_edges.resize(t.vertex_edge_offsets.back());
  std::vector<int> fill(t.vertex_edge_offsets.begin(), t.vertex_edge_offsets.end() - 1);
  for (int e = 0; e < t.num_edges(); ++e)
    for (const int v : t.edge_vertices[e]) t.vertex_edges[fill[v]++] = e;
}

void build_boundary(const HexMesh& mesh, HexTopology& t) {
  t.edge_boundary.assign(t.num_edges(), 0);
  t.vertex_boundary.assign(t.num_vertices, 0);
  for (int q = 0; q < t.num_quads(); ++q) {
    if (t.quad_hexes[q][1] >= 0) continue;
    t.boundary_quads.push_back(q);
    const int h = t.quad_hexes[q][0];
    const int f = static_cast<int>(std::find(t.hex_quads[h].begin(), t.hex_quads[h].end(), q) - t.hex_quads[h].begin());
    for (int i = 0; i < 4; ++i) {
      const int a = kFaces[f][i], b = kFaces[f][(i + 1) % 4];
      t.edge_boundary[t.hex_edges[h][kEdgeOf.of[a][b]]] = 1;
      t.vertex_boundary[mesh.hexes[h][a]] = 1;
    }
  }
}

}  // namespace

double corner_volume(const HexMesh& mesh, int h) {
  const auto& hex = mesh.hexes[h];
  double volume = 0;
  for (int c = 0; c < 8; ++c) {
    const auto& o = mesh.points[hex[c]];
    double d[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) d[i][k] = mesh.points[hex[kCornerNeighbors[c][i]]][k] - o[k];
    volume += d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
              d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
  }
  return volume;
}

HexTopology build_topology(const HexMesh& mesh) {
  check_elements(mesh);
  HexTopology t;
  t.num_vertices = static_cast<int>(mesh.points.size());
  build_vertex_hexes(mesh, t);
  build_quads(mesh, t);
  build_edges(mesh, t);
  build_boundary(mesh, t);
  return t;
}

HexTopology validate(const HexMesh& mesh) {
  HexTopology t = build_topology(mesh);
  const auto fail = [](const std::string& what) { throw Error("topology check failed: " + what); };
  std::vector<int> valence(t.num_edges(), 0), quad_uses(t.num_quads(), 0);
  for (int h = 0; h < static_cast<int>(mesh.hexes.size()); ++h) {
    const auto& hex = mesh.hexes[h];
    for (int f = 0; f < 6; ++f) {
      const int q = t.hex_quads[h][f];
      if (q < 0 || q >= t.num_quads()) fail(hex_name(h) + " has no quad for face " + std::to_string(f));
      if (t.quad_hexes[q][0] != h && t.quad_hexes[q][1] != h) fail(hex_name(h) + " is not listed by its quad");
      if (matching_face(hex, t.quad_vertices[q]) != f) fail(hex_name(h) + " face " + std::to_string(f) + " has other vertices");
      ++quad_uses[q];
    }
    for (int k = 0; k < 12; ++k) {
      const int e = t.hex_edges[h][k];
      const auto ab = std::minmax(hex[kEdges[k][0]], hex[kEdges[k][1]]);
      if (t.edge_vertices[e][0] != ab.first || t.edge_vertices[e][1] != ab.second)
        fail(hex_name(h) + " edge " + std::to_string(k) + " has other vertices");
      ++valence[e];
    }
  }
  for (int q = 0; q < t.num_quads(); ++q)
    if (quad_uses[q] != (t.quad_hexes[q][1] >= 0 ? 2 : 1)) fail("quad " + std::to_string(q) + " use count");
  std::vector<char> boundary_edge(t.num_edges(), 0);
  for (const int q : t.boundary_quads)
    for (int i = 0; i < 4; ++i) {
      const auto ab = std::minmax(t.quad_vertices[q][i], t.quad_vertices[q][(i + 1) % 4]);
      const int* first = t.vertex_edges.data() + t.vertex_edge_offsets[ab.first];
      const int* last = t.vertex_edges.data() + t.vertex_edge_offsets[ab.first + 1];
      const int* e = std::find_if(first, last, [&](int x) { return t.edge_vertices[x][1] == ab.second; });
      if (e == last) fail("boundary quad " + std::to_string(q) + " has an edge that is not in the edge list");
      boundary_edge[*e] = 1;
    }
  for (int e = 0; e < t.num_edges(); ++e) {
    if (valence[e] != t.edge_valence[e]) fail("edge " + std::to_string(e) + " valence");
    if (boundary_edge[e] != t.edge_boundary[e]) fail("edge " + std::to_string(e) + " boundary flag");
  }
  return t;
}

}  // namespace hexable
