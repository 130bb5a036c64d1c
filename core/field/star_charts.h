// The charts of the star of a vertex v (thesis 4.2, eq. 5.3): the tetrahedra containing v, reached
// from the first one (vertex_tets order) through the faces containing v, breadth first, each with
// the transport of the root chart to its chart, the product of the matchings along the path (so
// paths in the vertex link that avoid the edges at v). Read by the field graph, which compares
// edge axes at v in one chart, and by the one-ring test's exact shortcut (trivial monodromy).
#pragma once
#include <span>
#include <vector>

#include "core/field/oct_field.h"

namespace hexable {

// The walk's state, reused between vertices.
struct StarCharts {
  std::span<const int> tets;   // the star, ascending (vertex_tets)
  std::vector<Oct> transport;  // per star tetrahedron: root chart -> its chart (identity until reached)
  std::vector<char> seen;
  std::vector<int> queue;      // star indices in the order reached
  int index(int t) const;      // the position of tetrahedron t in the star (hexable::Error if absent)
  Oct to_chart(int t) const { return transport[index(t)]; }
};

// Walks the star of v. At each crossing of a half-face h through v, from a tetrahedron reached
// to the one at star index `to` (interior faces only), with r the transport that path gives it,
// calls step(h, to, r, first): first when `to` is reached for the first time (its transport is
// then r). The walk stops, returning false, when step returns false; true once every face of
// every tetrahedron reached was crossed.
template <class Step>
bool walk_star(const TetMesh& m, const OctField& f, int v, StarCharts& s, Step step) {
  s.tets = vertex_tets(m, v);
  s.transport.assign(s.tets.size(), Oct::identity());
  s.seen.assign(s.tets.size(), 0);
  s.queue.assign(1, 0);
  s.seen[0] = 1;
  for (std::size_t q = 0; q < s.queue.size(); ++q) {
    const int k = s.queue[q], t = s.tets[k];
    for (int i = 0; i < 4; ++i) {
      if (m.tets[t][i] == v) continue;  // the face opposite v does not contain v
      const int h = half_face(t, i), o = m.opposite[h];
      if (o < 0) continue;
      const int to = s.index(m.half_face_tet(o));
      const Oct r = f.matching[h] * s.transport[k];
      const bool first = !s.seen[to];
      if (first) {
        s.seen[to] = 1;
        s.transport[to] = r;
        s.queue.push_back(to);
      }
      if (!step(h, to, r, first)) return false;
    }
  }
  return true;
}

}  // namespace hexable
