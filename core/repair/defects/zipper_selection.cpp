#include "core/repair/defects/zipper_selection.h"

#include <algorithm>
#include <map>

namespace hexable {

ZipperSelection select_zipper_nodes(const FieldGraph& g, int long_segment) {
  // Fundamental zipper nodes and the two interior open arcs at each.
  std::map<int, std::vector<int>> at;  // vertex -> arcs ending there
  for (int i = 0; i < static_cast<int>(g.arcs.size()); ++i) {
    const SingularArc& a = g.arcs[i];
    if (a.closed || a.boundary) continue;
    const auto v = g.vertices(a);
    at[v.front()].push_back(i);
    if (v.back() != v.front()) at[v.back()].push_back(i);
  }
  std::map<int, std::array<int, 2>> fundamental;
  std::vector<int> zippers;
  for (const FieldNode& n : g.nodes) {
    if (n.cls != NodeClass::zipper) continue;
    zippers.push_back(n.vertex);
    const auto it = at.find(n.vertex);
    if (it != at.end() && it->second.size() == 2) fundamental[n.vertex] = {it->second[0], it->second[1]};
  }
  std::vector<int> selected;
  auto choose = [&](int v) {
    if (std::find(selected.begin(), selected.end(), v) == selected.end()) selected.push_back(v);
  };
  // Chains: walk from an arc end that is not a fundamental zipper node.
  std::vector<char> seen(g.arcs.size(), 0);
  auto walk = [&](int arc, int from) {
    std::vector<int> nodes;
    while (arc >= 0 && !seen[arc]) {
      seen[arc] = 1;
      const auto v = g.vertices(g.arcs[arc]);
      const int to = v.front() == from ? v.back() : v.front();
      const auto it = fundamental.find(to);
      if (it == fundamental.end()) break;
      nodes.push_back(to);
      arc = it->second[0] == arc ? it->second[1] : it->second[0];
      from = to;
    }
    if (nodes.size() % 2 == 1) choose(nodes.back());
  };
  for (const auto& [v, arcs] : at)
    if (!fundamental.count(v))
      for (int a : arcs) walk(a, v);
  for (const auto& [v, arcs] : fundamental)  // closed chains of zipper nodes
    if (!seen[arcs[0]]) walk(arcs[0], v);
  for (const auto& [v, arcs] : fundamental)
    if (g.arcs[arcs[0]].num_edges >= long_segment && g.arcs[arcs[1]].num_edges >= long_segment) choose(v);
  ZipperSelection s;
  s.selected = selected;
  for (int v : zippers)
    if (std::find(selected.begin(), selected.end(), v) == selected.end()) s.rest.push_back(v);
  return s;
}

}  // namespace hexable
