// Theorem 1 (thesis 7.2.3): every meshable node type arises from the regular
// node (the octahedron, signature (0,6,0)) by zipping +-1/4 arcs, i.e. by edge collapses and
// edge splits of its sphere link (enumerate/sphere_moves.h). Checked for the 11 interior types
// by breadth-first search over sphere links, which gives a shortest move sequence to each:
// once with every intermediate link inside valences 3..5, once allowing valence 6.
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
  std::string need6;
  for (const auto& e : table.interior().types) {
    const LinkCode code = code_of(e.link());
    const bool in5 = within5.count(code) > 0, in6 = within6.count(code) > 0;
    v.check(in6, e.id + " is not reachable even with valence 6");
    if (!in6) continue;
    int len6 = 0, len5 = 0;
    const std::string p6 = path_to(within6, code, len6);
    if (in5) {
      const std::string p5 = path_to(within5, code, len5);
      v.note(e.id + " " + describe(e.link()) + ": " + std::to_string(len5) + " moves within 3..5: " + p5 +
             (len6 < len5 ? "; " + std::to_string(len6) + " moves with valence 6: " + p6 : ""));
    } else {
      need6 += (need6.empty() ? "" : " ") + e.id;
      v.note(e.id + " " + describe(e.link()) + ": NOT reachable within valences 3..5; " + std::to_string(len6) +
             " moves through valence 6: " + p6);
    }
  }
  // Within valences 3..5 the moves reach 9 of the 11 types; exactly I08 [3^2 5^6] and the
  // icosahedron I11 [5^12] need a valence-6 step (as the claim's statement in the README says).
  v.check(need6 == "I08 I11", "the types that need an intermediate valence-6 link are '" + need6 +
                                  "', not I08 and the icosahedron I11");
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
  std::string line = "with vertex splits (inverse collapses) inside valences 3..5, distance from the octahedron:";
  for (const auto& e : table.interior().types) {
    const auto it = dist.find(code_of(e.link()));
    line += " " + e.id + "=" + (it == dist.end() ? std::string("unreachable") : std::to_string(it->second));
  }
  v.note(line);
}
