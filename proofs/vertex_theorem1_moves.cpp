// Theorem 1 (thesis 7.2.3): every meshable node type arises from the regular
// node (the octahedron, signature (0,6,0)) by zipping +-1/4 arcs, i.e. by edge collapses and
// edge splits of its sphere link (enumerate/sphere_moves.h). Checked for the 11 interior types
// by breadth-first search over sphere links, which gives a shortest move sequence to each:
// once with every intermediate link inside valences 3..5, once allowing valence 6.
// The search's results inside valences 3..5 are checked against a derivation that shares no
// code with it: sphere links with valences 3..5 are the 11 types, one per signature (eq. 2.2),
// and a move changes valences locally, so the signatures of the links one move before a type
// are read off the type's own link (predecessor_signatures below) and a search over the 11
// signatures gives which types are reachable and how far.
#include <algorithm>
#include <map>
#include <queue>

#include "core/topology/vertex_type_table.h"
#include "enumerate/sphere_moves.h"
#include "proofs/harness/claim.h"

namespace {
using hexable::LinkCode;
using hexable::VertexLink;

LinkCode code_of(const VertexLink& s) {
  hexable::LinkRotation rot;
  hexable::build_link_rotation(s, rot);
  return hexable::canonical_link(rot, hexable::MirrorImages::identified).code;
}

std::vector<int> valences(const VertexLink& s) {
  std::vector<int> val(s.num_vertices, 0);
  for (const auto& t : s.triangles)
    for (int x : t) ++val[x];
  return val;
}

// The valence multiset, "[3^2 4^3]".
std::string describe(const VertexLink& s) {
  std::map<int, int> hist;
  for (int d : valences(s)) ++hist[d];
  std::string out;
  for (const auto& [d, c] : hist) out += (out.empty() ? "" : " ") + std::to_string(d) + "^" + std::to_string(c);
  return "[" + out + "]";
}

// The neighbours of each link vertex in rotation order, from the oriented triangles.
std::vector<std::vector<int>> rings(const VertexLink& s) {
  std::vector<std::map<int, int>> next(s.num_vertices);  // around u: v -> w for triangle (u, v, w)
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) next[t[k]][t[(k + 1) % 3]] = t[(k + 2) % 3];
  std::vector<std::vector<int>> ring(s.num_vertices);
  for (int u = 0; u < s.num_vertices; ++u) {
    const int start = next[u].begin()->first;
    int w = start;
    do {
      ring[u].push_back(w);
      w = next[u].at(w);
    } while (w != start && ring[u].size() <= next[u].size());
  }
  return ring;
}

// (i, j, k): the link vertices of valence 3, 4, 5; empty when a valence is outside 3..5.
std::vector<int> signature_of(const std::vector<int>& degrees) {
  std::vector<int> sig(3, 0);
  for (int d : degrees) {
    if (d < 3 || d > 5) return {};
    ++sig[d - 3];
  }
  return sig;
}

// The signatures inside valences 3..5 of the links S that one move takes to `t`:
//  - S collapses to t: t's vertex y (valence m) splits into a and b, two neighbours c, d of y
//    become the apexes of the edge ab; a takes the arc of y's ring from c to d, b the rest, so
//    the valences are gap + 2 for a and m - gap + 2 for b, c and d gain one;
//  - an edge split of S gives t (with_edge_splits): t's new vertex x has valence 4, its ring
//    (a, c, b, d); S has x removed, the edge ab back (a and b not adjacent in t), c and d lose one.
std::vector<std::vector<int>> predecessor_signatures(const VertexLink& t, bool with_edge_splits) {
  const auto ring = rings(t);
  std::vector<int> deg;
  for (const auto& r : ring) deg.push_back(static_cast<int>(r.size()));
  std::vector<std::vector<int>> out;
  const auto add = [&](std::vector<int> d) {
    if (auto sig = signature_of(d); !sig.empty()) out.push_back(std::move(sig));
  };
  for (int y = 0; y < t.num_vertices; ++y) {
    const int m = deg[y];
    for (int i = 0; i < m; ++i)
      for (int j = i + 1; j < m; ++j) {
        std::vector<int> d = deg;
        ++d[ring[y][i]];
        ++d[ring[y][j]];
        d[y] = j - i + 2;
        d.push_back(m - (j - i) + 2);
        add(d);
      }
  }
  for (int x = 0; x < t.num_vertices && with_edge_splits; ++x) {
    if (deg[x] != 4) continue;
    for (int r = 0; r < 2; ++r) {
      const int a = ring[x][r], b = ring[x][r + 2];
      if (std::count(ring[a].begin(), ring[a].end(), b)) continue;
      std::vector<int> d = deg;
      --d[ring[x][r + 1]];
      --d[ring[x][(r + 3) % 4]];
      d.erase(d.begin() + x);
      add(d);
    }
  }
  return out;
}

// Moves from the octahedron to each type inside valences 3..5, by the predecessor signatures
// (edges both ways when `undirected`); a type missing from the result is unreachable.
std::map<std::string, int> signature_distances(const hexable::VertexTypeList& types, bool with_edge_splits,
                                               bool undirected) {
  std::map<std::vector<int>, std::string> id_of;
  for (const auto& e : types.types) id_of[e.signature] = e.id;
  std::map<std::string, std::vector<std::string>> forward;
  for (const auto& e : types.types)
    for (const auto& sig : predecessor_signatures(e.link(), with_edge_splits)) {
      const auto it = id_of.find(sig);
      if (it == id_of.end()) continue;  // no sphere link has that signature (eq. 2.2 and 2.1.3)
      forward[it->second].push_back(e.id);
      if (undirected) forward[e.id].push_back(it->second);
    }
  std::map<std::string, int> dist;
  const auto start = id_of.find({0, 6, 0});
  if (start == id_of.end()) return dist;
  std::queue<std::string> todo;
  dist[start->second] = 0;
  todo.push(start->second);
  while (!todo.empty()) {
    const std::string c = todo.front();
    todo.pop();
    for (const auto& n : forward[c])
      if (dist.emplace(n, dist[c] + 1).second) todo.push(n);
  }
  return dist;
}

struct Node {
  VertexLink link;
  LinkCode parent;
  std::string move;  // "collapse" / "split"
};

// Breadth-first search from the octahedron over links with valences <= max_valence and at
// most max_vertices vertices.
std::map<LinkCode, Node> explore(int max_valence, int max_vertices) {
  const VertexLink octahedron{6, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {5, 2, 1}, {5, 3, 2}, {5, 4, 3}, {5, 1, 4}}};
  std::map<LinkCode, Node> seen;
  std::queue<LinkCode> todo;
  const LinkCode start = code_of(octahedron);
  seen[start] = {octahedron, "", ""};
  todo.push(start);
  auto within = [&](const VertexLink& s) {
    if (s.num_vertices > max_vertices) return false;
    const auto val = valences(s);
    return *std::max_element(val.begin(), val.end()) <= max_valence;
  };
  while (!todo.empty()) {
    const LinkCode cur = todo.front();
    todo.pop();
    const VertexLink s = seen[cur].link;
    for (const auto& [a, b] : hexable::enumerate::link_edges(s)) {
      std::vector<std::pair<VertexLink, const char*>> next;
      if (auto c = hexable::enumerate::collapse_edge(s, a, b)) next.emplace_back(std::move(*c), "collapse");
      next.emplace_back(hexable::enumerate::split_edge(s, a, b), "split");
      for (auto& [t, move] : next) {
        if (!within(t)) continue;
        LinkCode code = code_of(t);
        if (seen.count(code)) continue;
        seen[code] = {std::move(t), cur, move};
        todo.push(std::move(code));
      }
    }
  }
  return seen;
}

std::string path_to(const std::map<LinkCode, Node>& seen, const LinkCode& target, int& length) {
  std::vector<std::string> steps;
  for (LinkCode c = target; !seen.at(c).parent.empty(); c = seen.at(c).parent)
    steps.push_back(seen.at(c).move + " -> " + describe(seen.at(c).link));
  length = static_cast<int>(steps.size());
  std::string out = "[4^6]";
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) out += ", " + *it;
  return out;
}
}  // namespace

HEXABLE_CLAIM(vertex_theorem1_moves,
              "every interior vertex type is reachable from the octahedron by edge collapses and "
              "splits (zipping +-1/4 arcs); shortest sequences reported with valences <= 5 and <= 6",
              "thesis 7.2.3, Theorem 1", false) {
  const auto table = hexable::VertexTypeTable::load(ctx.data_dir + "/vertex_types");
  // Degrees <= 5 force at most 12 vertices; with valence 6 allowed, 14 leaves room above the
  // icosahedron's 12.
  const auto within5 = explore(5, 12);
  const auto within6 = explore(6, 14);
  v.note("links reachable: " + std::to_string(within5.size()) + " with valences <= 5, " +
         std::to_string(within6.size()) + " with valences <= 6 and <= 14 vertices");
  std::string need6, unreachable_by_signatures;
  const auto by_signatures = signature_distances(table.interior(), true, false);
  for (const auto& e : table.interior().types) {
    const auto derived = by_signatures.find(e.id);
    if (derived == by_signatures.end()) unreachable_by_signatures += (unreachable_by_signatures.empty() ? "" : " ") + e.id;
    const LinkCode code = code_of(e.link());
    const bool in5 = within5.count(code) > 0, in6 = within6.count(code) > 0;
    v.check(in6, e.id + " is not reachable even with valence 6");
    if (!in6) continue;
    int len6 = 0, len5 = 0;
    const std::string p6 = path_to(within6, code, len6);
    if (in5) {
      const std::string p5 = path_to(within5, code, len5);
      v.check(derived != by_signatures.end() && derived->second == len5,
              e.id + ": " + std::to_string(len5) + " moves within 3..5 by the search, " +
                  (derived == by_signatures.end() ? std::string("unreachable")
                                                  : std::to_string(derived->second)) +
                  " by the signatures");
      v.note(e.id + " " + describe(e.link()) + ": " + std::to_string(len5) + " moves within 3..5: " + p5 +
             (len6 < len5 ? "; " + std::to_string(len6) + " moves with valence 6: " + p6 : ""));
    } else {
      need6 += (need6.empty() ? "" : " ") + e.id;
      v.note(e.id + " " + describe(e.link()) + ": NOT reachable within valences 3..5; " + std::to_string(len6) +
             " moves through valence 6: " + p6);
    }
  }
  // Within valences 3..5 the moves reach 9 of the 11 types: the search and the signatures must
  // name the same two (I08 [3^2 5^6] and the icosahedron I11 [5^12] with the table's ids).
  v.check(!need6.empty() && need6 == unreachable_by_signatures,
          "the types that need an intermediate valence-6 link are '" + need6 + "' by the search, '" +
              unreachable_by_signatures + "' by the signatures");
  v.note("types that need an intermediate valence-6 link: " + need6);

  // Reading "edge split" instead as the inverse of a collapse (a vertex split), the moves are
  // the collapse graph's edges taken both ways; within valences 3..5 its vertices are the 11
  // types themselves.
  std::map<LinkCode, std::vector<LinkCode>> graph;
  std::map<LinkCode, std::string> id_of;
  for (const auto& e : table.interior().types) id_of[code_of(e.link())] = e.id;
  for (const auto& e : table.interior().types) {
    const VertexLink s = e.link();
    for (const auto& [a, b] : hexable::enumerate::link_edges(s)) {
      const auto c = hexable::enumerate::collapse_edge(s, a, b);
      if (!c) continue;
      const auto it = id_of.find(code_of(*c));
      if (it == id_of.end()) continue;  // leaves valences 3..5
      graph[it->first].push_back(code_of(s));
      graph[code_of(s)].push_back(it->first);
    }
  }
  std::map<LinkCode, int> dist;
  for (const auto& e : table.interior().types)
    if (e.signature == std::vector<int>{0, 6, 0}) dist[code_of(e.link())] = 0;
  if (!v.check(dist.size() == 1, "no octahedron (0,6,0) in the table")) return;
  std::queue<LinkCode> todo;
  todo.push(dist.begin()->first);
  while (!todo.empty()) {
    const LinkCode c = todo.front();
    todo.pop();
    for (const auto& n : graph[c])
      if (dist.emplace(n, dist[c] + 1).second) todo.push(n);
  }
  const auto collapses_only = signature_distances(table.interior(), false, true);
  std::string line = "with vertex splits (inverse collapses) inside valences 3..5, distance from the octahedron:";
  for (const auto& e : table.interior().types) {
    const auto it = dist.find(code_of(e.link()));
    const auto derived = collapses_only.find(e.id);
    const int d = it == dist.end() ? -1 : it->second, want = derived == collapses_only.end() ? -1 : derived->second;
    v.check(d == want, e.id + ": distance " + std::to_string(d) + " by the collapse graph, " + std::to_string(want) +
                           " by the signatures (-1: unreachable)");
    line += " " + e.id + "=" + (d < 0 ? std::string("unreachable") : std::to_string(d));
  }
  v.note(line);
}
