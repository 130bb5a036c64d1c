#include "core/mesh/dual_tree.h"

#include <vector>

namespace hexable {

void walk_dual_tree(const TetMesh& m, const std::function<void(int)>& root,
                    const std::function<void(int, int, int)>& tree_face) {
  const int n = m.num_tets();
  std::vector<char> done(n, 0);
  std::vector<int> queue;
  queue.reserve(n);
  for (int r = 0; r < n; ++r) {
    if (done[r]) continue;
    done[r] = 1;
    root(r);
    queue.assign(1, r);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int i = queue[q];
      for (int k = 0; k < 4; ++k) {
        const int h = half_face(i, k), o = m.opposite[h];
        if (o < 0) continue;
        const int j = m.half_face_tet(o);
        if (done[j]) continue;
        done[j] = 1;
        tree_face(i, h, j);
        queue.push_back(j);
      }
    }
  }
}

}  // namespace hexable
