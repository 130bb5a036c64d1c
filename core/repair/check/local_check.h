// The meshability check of a few vertices without the whole mesh: the star of each vertex (the
// tetrahedra incident to it, a ball or half ball) is copied into a submesh with its frames,
// matchings and feature tags, and checked there. A vertex's class depends only on its star --
// the fans of its edges and the transports of its node classification lie in it, and it is on
// the star's boundary exactly when it is on the mesh's -- so the answer for these vertices
// is the one check_meshability() gives on the whole mesh (tests compare the two). Repairs use it
// to accept a candidate operation only when it lowers the count where it acts.
#pragma once
#include <vector>

#include "core/repair/check/meshability.h"

namespace hexable {

// The number of `vertices` (distinct ids) that are not locally meshable.
int local_non_meshable_vertices(const TetMesh& m, const OctField& f, const std::vector<int>& vertices,
                                const SignatureTable& table);

// The same, also counting how many of the non-meshable ones are zipper nodes (7.2.3): the
// zipper detachment of step (3) and the polar-sector repair S3 trade other defects for them.
struct LocalCounts {
  int non_meshable = 0, zipper = 0;
  int other() const { return non_meshable - zipper; }
};
LocalCounts local_counts(const TetMesh& m, const OctField& f, const std::vector<int>& vertices,
                         const SignatureTable& table);

}  // namespace hexable
