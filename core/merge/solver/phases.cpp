// The phases of DetermineMatchings before any search (thesis 5.1.3, Algorithms 2-4): singular
// fans and arc paths, node paths, stars of singular vertices, boundary fans, the volume forest,
// each followed by propagation and the gauge step.
#include "core/merge/problem/node_paths.h"
#include "core/merge/solver/solver.h"
#include "core/util/random.h"

namespace hexable::merge_solver {

bool Solver::phases() {
  const TetMesh& m = sys_.mesh;
  const MergeProblem& p = sys_.problem;
  const int ne = m.num_edges();
  const auto fan = [&](int e, std::vector<int>& list) {
    list.insert(list.end(), sys_.steps.begin() + sys_.con_off[e], sys_.steps.begin() + sys_.con_off[e + 1]);
  };
  for (int c = 0; c < sys_.num_constraints; ++c) push_con(c);
  if (!propagate()) return false;
  std::vector<int> list;
  // Algorithm 2: singular edge fans, then tangent continuity and sector paths.
  for (int e = 0; e < ne; ++e)
    if (p.index4[e] != 0) fan(e, list);
  seed(std::move(list));
  if (!drain(Mode::strict)) return false;
  // Tangent continuity and sector paths join the tubes of arcs (Algorithm 2); corner, star and
  // normal paths join tubes at nodes and to the boundary before the volume forest exists, while
  // the tetrahedra of their vertex stars are still free (Algorithm 4, lines 1-5 and 13-14).
  for (int pass = 0; pass < 2; ++pass)
    for (int c = 0; c < static_cast<int>(p.nodes.size()); ++c) {
      const bool arc = p.nodes[c].kind == NodeKind::tangent || p.nodes[c].kind == NodeKind::sector;
      const int* path = sys_.steps.data() + sys_.con_off[sys_.first_node + c];
      if (arc == (pass == 0) && !merge_free(path, sys_.steps.data() + sys_.con_off[sys_.first_node + c + 1])) return false;
    }
  if (!drain(Mode::strict)) return false;
  // Stars of singular vertices (docs/merging.md): the star of each vertex of a singular edge
  // joins its tube through the faces at the vertex, before the volume forest reaches it from
  // outside. Where the star's other tetrahedra were free, the determined faces in the link of an
  // interior vertex on one arc (a sphere) are then the two singular fans and a tree, so zippering
  // (eq. 5.12) closes the fan of every other edge at the vertex in turn; grown from outside, the
  // star left a cycle of open faces around the arc, whose one value the search had to choose.
  if (o_.star_zippering)
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (!on_singular_edge_[v]) continue;
      const std::vector<int> faces = singular_star_faces(m, p.index4, v);
      if (!merge_free(faces.data(), faces.data() + faces.size())) return false;
    }
  if (!drain(Mode::strict)) return false;
  growth_ = true;
  // Algorithm 3: boundary fans (the interior dual paths of boundary dual edges).
  list.clear();
  for (int e = 0; e < ne; ++e)
    if (m.edge_boundary[e] && p.index4[e] == 0) fan(e, list);
  seed(std::move(list));
  if (!drain(Mode::strict)) return false;
  // Algorithm 4: the volume forest grown from the boundary tetrahedra.
  list.clear();
  std::vector<char> seen(m.num_tets(), 0);
  std::vector<int> order;
  for (int t = 0; t < m.num_tets(); ++t)
    if (p.tet_boundary[t] >= 0) {
      seen[t] = 1;
      order.push_back(t);
    }
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int i = 0; i < 4; ++i) {
      const int o = m.opposite[4 * order[k] + i];
      list.push_back(4 * order[k] + i);
      if (o >= 0 && !seen[o / 4]) {
        seen[o / 4] = 1;
        order.push_back(o / 4);
      }
    }
  seed(std::move(list));
  if (!drain(Mode::strict)) return false;
  open_at_start_ = open_at_singular_vertices();
  return true;
}

// Interior faces at vertices of singular edges still open (MergeOptions::star_zippering).
long Solver::open_at_singular_vertices() const {
  const TetMesh& m = sys_.mesh;
  long open = 0;
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < h || known(h)) continue;  // each interior face once
    for (int i = 0; i < 4; ++i)
      if (i != h % 4 && on_singular_edge_[m.tets[h / 4][i]]) {
        ++open;
        break;
      }
  }
  return open;
}

// Queues the matchings of these half-faces for the gauge step, in order (shuffled under
// MergeOptions::shuffle_seed).
void Solver::seed(std::vector<int> half_faces) {
  if (o_.shuffle_seed) {
    Rng rng(o_.shuffle_seed ^ half_faces.size());
    for (int k = static_cast<int>(half_faces.size()) - 1; k > 0; --k) std::swap(half_faces[k], half_faces[rng.below(k + 1)]);
  }
  for (int h : half_faces)
    if (sys_.var_of[h] >= 0) push_var(sys_.var_of[h]);
}

}  // namespace hexable::merge_solver
