// What a vertex move must keep of the check's reading of the field (meshability.h). Positions
// enter it through the edge directions: the sign of an edge's index is read along the frame axis
// nearest to the edge, and a node's classification reads the directions of its singular edges,
// so moving a vertex can flip an edge of index +1/4 to -1/4 where the edge runs nearly across its
// rotation axis (the valence flip thesis 7.4.3 reports after relocation). Interior angle sums
// (2 pi) and the angles of surfaces moved within their planes do not change. The guard accepts
// a move of v only when every edge at v keeps its type and the singular vertices among v and its
// neighbours keep their local counts (local_check.h), so the field's singularity graph and the
// check's verdict stay exactly as they were. The thesis instead lets the flips happen and repairs
// them in the next round; so does `--method thesis` (the guard is off there, docs/repair.md).
#pragma once
#include "core/field/oct_field.h"
#include "core/repair/check/meshability.h"

namespace hexable {

class GraphGuard {
 public:
  // enabled = false: every move is accepted, as in the thesis (the check is read again after
  // each alignment; docs/repair.md, "The graph guard").
  GraphGuard(const OctField& f, const SignatureTable& table, bool enabled = true)
      : f_(f), table_(table), enabled_(enabled) {}
  // Whether moving v to x keeps the check's reading at v (m.points is restored before returning).
  bool keeps(TetMesh& m, int v, const Vec3& x) const;

 private:
  const OctField& f_;
  const SignatureTable& table_;
  bool enabled_ = true;
};

}  // namespace hexable
