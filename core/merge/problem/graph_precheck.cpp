#include "core/merge/problem/graph_precheck.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/util/error.h"

namespace hexable {

namespace {

// A singular edge as seen from one of its ends: on the boundary or not, and 4 * index.
using EdgeKey = std::pair<bool, int>;
using Multiset = std::vector<EdgeKey>;

// The singular edges of every table type (link vertices with v != 4 inside, v != 2 on the rim).
std::set<Multiset> table_multisets(const VertexTypeList& list) {
  std::set<Multiset> out;
  for (const VertexTypeEntry& t : list.types) {
    Multiset s;
    for (int i = 0; i < static_cast<int>(t.valence.size()); ++i) {
      const bool rim = std::find(t.boundary.begin(), t.boundary.end(), i) != t.boundary.end();
      const int v = t.valence[i];
      if (rim ? v != 2 : v != 4) s.push_back({rim, rim ? 2 - v : 4 - v});
    }
    std::sort(s.begin(), s.end());
    out.insert(std::move(s));
  }
  return out;
}

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

std::string quarter(int q4) { return Rational(q4, 4).str(); }

std::string describe(const Multiset& s) {
  std::string out = "{";
  for (std::size_t i = 0; i < s.size(); ++i)
    out += (i ? ", " : "") + quarter(s[i].second) + (s[i].first ? " boundary" : " interior");
  return out + "}";
}

}  // namespace

PrecheckResult precheck_graph(const MergeProblem& p, const VertexTypeTable& table) {
  const TetMesh& m = p.mesh;
  if (static_cast<int>(p.index4.size()) != m.num_edges())
    throw Error("merge problem: " + std::to_string(p.index4.size()) + " edge indices for " +
                std::to_string(m.num_edges()) + " edges");
  PrecheckResult r;
  const int nv = m.num_vertices();
  std::vector<std::vector<int>> star(nv);  // singular edges at each vertex
  for (int e = 0; e < m.num_edges(); ++e)
    if (p.index4[e] != 0)
      for (int v : m.edges[e]) star[v].push_back(e);
  std::vector<char> node(nv, 0);
  for (const NodeConstraint& c : p.nodes)
    if (c.kind == NodeKind::corner && c.centre >= 0 && c.centre < nv) node[c.centre] = 1;
  for (int v = 0; v < nv; ++v) {
    const auto& s = star[v];
    if (s.empty()) continue;
    if (s.size() != 2 || m.edge_boundary[s[0]] != m.edge_boundary[s[1]]) node[v] = 1;
  }
  auto edges_at = [&](int v) {
    std::string w = vert_name(v) + " (";
    for (std::size_t i = 0; i < star[v].size(); ++i) w += (i ? ", " : "") + edge_name(star[v][i]);
    return w + ")";
  };

  // Arcs through non-node vertices (thesis 5.1.1, C4a).
  for (int v = 0; v < nv; ++v) {
    if (node[v] || star[v].empty()) continue;
    const int a = star[v][0], b = star[v][1];
    if (p.index4[a] != p.index4[b])
      r.failures.push_back({"tangent continuity", edges_at(v),
                            "the arc changes index from " + quarter(p.index4[a]) + " to " + quarter(p.index4[b]) +
                                " at a vertex that is not a node"});
    if (!m.edge_boundary[a] && m.vertex_boundary[v])
      r.failures.push_back({"boundary", edges_at(v), "an interior arc touches the boundary away from a node"});
  }

  // Node types (2.1.3) and their eq. 2.3 terms, with T from Euler's formula.
  const std::set<Multiset> known[2] = {table_multisets(table.interior()), table_multisets(table.boundary())};
  std::vector<Rational> discrepancy(nv, 0);
  for (int v = 0; v < nv; ++v) {
    if (!node[v]) continue;
    ++r.nodes;
    const bool bnd = m.vertex_boundary[v];
    const VertexTypeList& list = bnd ? table.boundary() : table.interior();
    Multiset s;
    int sum_v = 0, euler = bnd ? 6 : 12;
    bool in_bounds = true;
    Rational half_indices = 0;
    for (int e : star[v]) {
      const bool rim = m.edge_boundary[e];
      const int q = p.index4[e], val = (rim ? 2 : 4) - q;
      s.push_back({rim, q});
      sum_v += val;
      euler -= rim ? 3 - val : 6 - val;
      in_bounds =
          in_bounds && contains(rim ? list.convention.boundary_valences : list.convention.interior_valences, val);
      half_indices += Rational(q, 8);
    }
    std::sort(s.begin(), s.end());
    // euler = 2 n4 (+ n2 on the boundary) over the regular edges; 3 T = sum_v + 2 euler.
    const int three_t = sum_v + 2 * euler;
    if (euler < 0 || (!bnd && euler % 2 != 0) || three_t % 3 != 0 || three_t <= 0) {
      r.failures.push_back({"node type", edges_at(v),
                            std::string("no ") + (bnd ? "disc" : "sphere") + " triangulation has the singular edges " +
                                describe(s) + " (Euler's formula)"});
      continue;
    }
    const int t = three_t / 3;
    const auto& conv = list.convention;
    in_bounds = in_bounds && (!conv.max_hexahedra || t <= *conv.max_hexahedra);
    if (!known[bnd ? 1 : 0].count(s)) {
      PrecheckIssue issue{"node type", edges_at(v),
                          std::string(bnd ? "boundary" : "interior") + " node with singular edges " + describe(s) +
                              " (" + std::to_string(t) + " hexahedra)"};
      if (in_bounds) {
        issue.detail += " is no vertex type of the table";
        r.failures.push_back(std::move(issue));
      } else {
        issue.detail += " is beyond the bounds of the table; not checked";
        r.unchecked.push_back(std::move(issue));
      }
    }
    const Rational term = bnd ? Rational(4 - t, 8) : Rational(8 - t, 8);
    r.eq_2_3 += term;
    discrepancy[v] = term - half_indices;
  }

  // Open arcs, cut where the index changes; each cut vertex counts -1/2 of its indices.
  std::vector<char> done(m.num_edges(), 0);
  for (int e0 = 0; e0 < m.num_edges(); ++e0) {
    if (p.index4[e0] == 0 || done[e0]) continue;
    ++r.arcs;
    const int q = p.index4[e0];
    bool closed = false;
    done[e0] = 1;
    for (int v0 : m.edges[e0]) {
      int v = v0, e = e0;
      for (;;) {
        if (node[v]) break;
        const int next = star[v][0] == e ? star[v][1] : star[v][0];
        if (p.index4[next] != q) {
          discrepancy[v] -= Rational(q, 8);
          break;
        }
        if (done[next]) {
          closed = true;
          break;
        }
        done[next] = 1;
        e = next;
        v = m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0];
      }
      if (closed) break;
    }
    if (!closed) r.eq_2_3 -= Rational(q, 4);
  }
  if (!r.eq_2_3.is_zero()) {
    std::string terms;
    int listed = 0;
    for (int v = 0; v < nv && listed < 20; ++v)
      if (!discrepancy[v].is_zero()) terms += (listed++ ? ", " : "") + vert_name(v) + " " + discrepancy[v].str();
    r.failures.push_back(
        {"eq. 2.3", "graph", "sum " + r.eq_2_3.str() + " != 0; vertex terms minus half their edge indices: " + terms});
  }
  return r;
}

}  // namespace hexable
