// Union-find over a parent array (parent[x] == x at a root; join by parent[root a] = root b),
// with path halving. Used where components are joined: link shapes, pillowing, boundary
// components of eq. 2.4, feature curves.
#pragma once
#include <span>

namespace hexable {

inline int find_root(std::span<int> parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace hexable
