#include "tests/support/random_link.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

namespace hexable::test {
namespace {

using Tri = std::array<int, 3>;

// The triangle holding the directed edge a -> b, or -1.
int with_edge(const std::vector<Tri>& tris, int a, int b) {
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (tris[i][k] == a && tris[i][(k + 1) % 3] == b) return static_cast<int>(i);
  return -1;
}

int valence(const std::vector<Tri>& tris, int v) {
  int n = 0;
  for (const Tri& t : tris) n += t[0] == v || t[1] == v || t[2] == v;
  return n;
}

// Flips the edge a -> b of triangle i = (a, b, c) with its neighbour (b, a, d) into c -- d, when
// that keeps the sphere simplicial.
void try_flip(std::vector<Tri>& tris, int i, int k) {
  const int a = tris[i][k], b = tris[i][(k + 1) % 3], c = tris[i][(k + 2) % 3];
  const int j = with_edge(tris, b, a);
  if (j < 0) return;
  int d = -1;
  for (int x : tris[j])
    if (x != a && x != b) d = x;
  if (with_edge(tris, c, d) >= 0 || with_edge(tris, d, c) >= 0) return;
  if (valence(tris, a) <= 3 || valence(tris, b) <= 3) return;
  tris[i] = {c, a, d};
  tris[j] = {d, b, c};
}

}  // namespace

VertexLink random_sphere(Rng& rng, int vertices) {
  std::vector<Tri> tris{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  for (int v = 4; v < vertices; ++v) {
    const Tri t = tris[rng.below(static_cast<int>(tris.size()))];
    std::erase(tris, t);
    tris.push_back({t[0], t[1], v});
    tris.push_back({t[1], t[2], v});
    tris.push_back({t[2], t[0], v});
  }
  for (int f = 0, flips = 2 * vertices; f < flips; ++f)
    try_flip(tris, rng.below(static_cast<int>(tris.size())), rng.below(3));
  return {vertices, tris};
}

VertexLink random_disc(Rng& rng, int vertices) {
  if (vertices >= 4 && rng.below(2) == 0) {
    VertexLink s = random_sphere(rng, vertices);
    s.triangles.erase(s.triangles.begin() + rng.below(static_cast<int>(s.triangles.size())));
    return s;
  }
  const VertexLink s = random_sphere(rng, vertices + 1);
  const int gone = rng.below(vertices + 1);
  VertexLink d{vertices, {}};
  for (const Tri& t : s.triangles) {
    if (t[0] == gone || t[1] == gone || t[2] == gone) continue;
    Tri r = t;
    for (int& x : r) x -= x > gone;
    d.triangles.push_back(r);
  }
  return d;
}

VertexLink random_link(Rng& rng, LinkKind kind, int vertices) {
  if (kind == LinkKind::sphere) return random_sphere(rng, vertices);
  if (kind == LinkKind::disc) return random_disc(rng, vertices);
  VertexLink l = rng.below(2) == 0 ? random_sphere(rng, std::max(vertices, 4)) : random_disc(rng, std::max(vertices, 4));
  Tri& t = l.triangles[rng.below(static_cast<int>(l.triangles.size()))];
  std::swap(t[0], t[1]);
  return l;
}

VertexLink scrambled(const VertexLink& l, Rng& rng) {
  std::vector<int> perm(l.num_vertices);
  std::iota(perm.begin(), perm.end(), 0);
  for (int i = l.num_vertices - 1; i > 0; --i) std::swap(perm[i], perm[rng.below(i + 1)]);
  VertexLink out{l.num_vertices, {}};
  for (const auto& t : l.triangles) {
    Tri r{perm[t[0]], perm[t[1]], perm[t[2]]};
    std::rotate(r.begin(), r.begin() + rng.below(3), r.end());
    out.triangles.push_back(r);
  }
  for (int i = static_cast<int>(out.triangles.size()) - 1; i > 0; --i)
    std::swap(out.triangles[i], out.triangles[rng.below(i + 1)]);
  return out;
}

}  // namespace hexable::test
