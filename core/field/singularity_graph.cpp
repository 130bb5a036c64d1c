#include "core/field/singularity_graph.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/util/error.h"

namespace hexable {

namespace {

Dir opposite_dir(Dir d) { return make_dir(dir_axis(d), -dir_sign(d)); }

// Charts of the star of v reached from its first tetrahedron through faces containing v:
// transport[k] maps the root chart to the chart of star tetrahedron k.
struct Star {
  std::vector<int> tets;
  std::vector<Oct> transport;
  Oct to_chart(int t) const {
    const auto it = std::lower_bound(tets.begin(), tets.end(), t);
    if (it == tets.end() || *it != t) throw Error(tet_name(t) + " is not in the vertex star");
    return transport[it - tets.begin()];
  }
};

Star star_charts(const TetMesh& m, const OctField& f, int v) {
  Star s;
  const int begin = m.vert_offset[v], end = m.vert_offset[v + 1];
  s.tets.assign(m.vert_tets.begin() + begin, m.vert_tets.begin() + end);
  s.transport.assign(s.tets.size(), Oct::identity());
  std::vector<char> seen(s.tets.size(), 0);
  std::vector<int> queue = {0};
  seen[0] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int k = queue[q], t = s.tets[k];
    for (int i = 0; i < 4; ++i) {
      if (m.tets[t][i] == v) continue;  // the face opposite v does not contain v
      const int o = m.opposite[4 * t + i];
      if (o < 0) continue;
      // Star tetrahedra are in ascending order (build_vertex_stars).
      const int k2 = static_cast<int>(std::lower_bound(s.tets.begin(), s.tets.end(), o / 4) - s.tets.begin());
      if (seen[k2]) continue;
      seen[k2] = 1;
      s.transport[k2] = f.matching[4 * t + i] * s.transport[k];
      queue.push_back(k2);
    }
  }
  return s;
}

// The axis of admissible edge e leaving vertex v, in the root chart of the star.
Dir outward_axis(const TetMesh& m, const Star& s, const EdgeType& t, int e, int v) {
  const Dir a = s.to_chart(t.axis_tet).inverse().apply(t.axis);
  return m.edges[e][0] == v ? a : opposite_dir(a);
}

bool same_kind(const EdgeType& a, const EdgeType& b) {
  return a.kind == b.kind && a.boundary == b.boundary && a.index4 == b.index4 &&
         (a.kind != EdgeKind::compound || a.boundary || a.holonomy.cls() == b.holonomy.cls());
}

bool signature_in_table(const SignatureTable& table, int i, int k) {
  const int twice_j = 12 - 3 * i - k;
  if (twice_j < 0 || twice_j % 2 != 0) return false;
  const std::array<int, 3> sig = {i, twice_j / 2, k};
  return table.empty() || std::find(table.begin(), table.end(), sig) != table.end();
}

}  // namespace

const char* node_class_name(NodeClass c) {
  switch (c) {
    case NodeClass::valid: return "valid";
    case NodeClass::zipper: return "zipper";
    case NodeClass::turning_point: return "turning_point";
    case NodeClass::compound: return "compound";
    case NodeClass::unmatched: return "unmatched";
  }
  return "?";
}

std::string quarter_string(int index4) {
  if (index4 == 0) return "0";
  int num = index4, den = 4;
  while (num % 2 == 0 && den > 1) num /= 2, den /= 2;
  return den == 1 ? std::to_string(num) : std::to_string(num) + "/" + std::to_string(den);
}

SignatureTable load_interior_signatures(const std::string& json_path) {
  std::ifstream in(json_path);
  if (!in) return {};
  SignatureTable table;
  try {
    const auto j = nlohmann::json::parse(in);
    for (const auto& t : j.at("types")) table.push_back(t.at("signature").get<std::array<int, 3>>());
  } catch (const nlohmann::json::exception& e) {
    throw Error(json_path + ": not a vertex type table (" + e.what() + ")");
  }
  return table;
}

bool classify_vertex(const TetMesh& m, const OctField& f, const SignatureTable& table, int v,
                     std::span<const int> ev, std::span<const EdgeType> types, FieldNode& node) {
  const int n = static_cast<int>(ev.size());
  int compound = 0, plus = 0, minus = 0, other = 0, bnd = 0;
  for (const EdgeType& t : types) {
    if (t.kind == EdgeKind::compound) ++compound;
    else if (t.boundary) ++bnd;
    else if (t.index4 == 1) ++plus;
    else if (t.index4 == -1) ++minus;
    else ++other;
  }
  std::array<Dir, 3> out{};
  if (compound == 0 && (n == 2 || n == 3)) {
    const Star s = star_charts(m, f, v);
    for (int k = 0; k < n; ++k) out[k] = outward_axis(m, s, types[k], ev[k], v);
  }
  const EdgeType *t0 = &types[0], *t1 = n > 1 ? &types[1] : nullptr;
  if (n == 2 && same_kind(*t0, *t1) && (t0->kind == EdgeKind::compound || out[0] == opposite_dir(out[1])))
    return false;
  node = FieldNode{};
  node.vertex = v;
  node.boundary = m.vertex_boundary[v];
  node.plus = plus, node.minus = minus, node.other = other + compound, node.boundary_edges = bnd;
  const bool interior_pair = n == 2 && !t0->boundary && !t1->boundary;
  if (compound > 0) {
    node.cls = NodeClass::compound;
  } else if (interior_pair && t0->index4 == -t1->index4 && std::abs(t0->index4) == 1 && out[0] == out[1]) {
    node.cls = NodeClass::zipper;
  } else if (n == 3 && bnd == 0 && [&] {
               for (int z = 0; z < 3; ++z) {
                 const int x = (z + 1) % 3, y = (z + 2) % 3;
                 if (out[x] == out[y] && out[z] == opposite_dir(out[x]) &&
                     types[x].index4 + types[y].index4 == types[z].index4)
                   return true;
               }
               return false;
             }()) {
    node.cls = NodeClass::zipper;
  } else if (interior_pair && t0->index4 == t1->index4) {
    node.cls = NodeClass::turning_point;
  } else if (!node.boundary) {
    node.table_match = other == 0 && signature_in_table(table, plus, minus);
    node.cls = node.table_match ? NodeClass::valid : NodeClass::unmatched;
  }
  return true;
}

FieldGraph field_singularity_graph(const TetMesh& m, const OctField& f, const SignatureTable& table) {
  FieldGraph g;
  g.types = edge_types(m, f);
  const int nv = m.num_vertices(), ne = m.num_edges();
  // Singular edges incident to each vertex (CSR).
  std::vector<int> inc_offset(nv + 1, 0);
  for (int e = 0; e < ne; ++e)
    if (g.types[e].kind != EdgeKind::regular)
      for (int v : m.edges[e]) ++inc_offset[v + 1];
  for (int v = 0; v < nv; ++v) inc_offset[v + 1] += inc_offset[v];
  std::vector<int> inc(inc_offset[nv]), fill(inc_offset.begin(), inc_offset.end() - 1);
  for (int e = 0; e < ne; ++e)
    if (g.types[e].kind != EdgeKind::regular) inc[fill[m.edges[e][0]]++] = e, inc[fill[m.edges[e][1]]++] = e;

  const int singular = inc_offset[nv] / 2;
  g.arcs.reserve(singular);
  g.arc_edges.reserve(singular);
  g.arc_vertices.reserve(2 * static_cast<std::size_t>(singular));
  // Pass-through vertices (interior points of arcs) and nodes.
  std::vector<char> pass(nv, 0);
  std::vector<EdgeType> local;
  for (int v = 0; v < nv; ++v) {
    const int n = inc_offset[v + 1] - inc_offset[v];
    if (n == 0) continue;
    const std::span<const int> ev(inc.data() + inc_offset[v], n);
    local.clear();
    for (int e : ev) local.push_back(g.types[e]);
    FieldNode node;
    if (classify_vertex(m, f, table, v, ev, local, node)) g.nodes.push_back(node);
    else pass[v] = 1;
  }

  // Arcs: walk from each unassigned singular edge through pass-through vertices.
  g.edge_arc.assign(ne, -1);
  auto next_edge = [&](int v, int e) {
    const int* ev = inc.data() + inc_offset[v];
    return ev[0] == e ? ev[1] : ev[0];
  };
  auto other_end = [&](int e, int v) { return m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0]; };
  for (int e0 = 0; e0 < ne; ++e0) {
    if (g.types[e0].kind == EdgeKind::regular || g.edge_arc[e0] >= 0) continue;
    const int id = static_cast<int>(g.arcs.size());
    FieldArc arc;
    arc.kind = g.types[e0].kind, arc.index4 = g.types[e0].index4, arc.boundary = g.types[e0].boundary;
    arc.first_edge = static_cast<int>(g.arc_edges.size());
    arc.first_vertex = static_cast<int>(g.arc_vertices.size());
    // Back up to the start: from e0's first vertex against the arc until a node or e0 again.
    int e = e0, v = m.edges[e0][0];
    while (pass[v]) {
      const int p = next_edge(v, e);
      if (p == e0) break;
      e = p;
      v = other_end(e, v);
    }
    arc.closed = pass[v] && next_edge(v, e) == e0;
    if (arc.closed) e = e0, v = m.edges[e0][0];
    g.arc_vertices.push_back(v);
    for (;;) {
      g.arc_edges.push_back(e);
      g.edge_arc[e] = id;
      v = other_end(e, v);
      g.arc_vertices.push_back(v);
      if (!pass[v]) break;
      e = next_edge(v, e);
      if (g.edge_arc[e] == id) break;
    }
    arc.num_edges = static_cast<int>(g.arc_edges.size()) - arc.first_edge;
    g.arcs.push_back(arc);
  }
  return g;
}

}  // namespace hexable
