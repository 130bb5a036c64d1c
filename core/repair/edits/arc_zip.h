// Arc zipping and unzipping of index +-1/4 arcs (thesis 7.2.2, 7.3.1, Fig. 7.8). The disk D
// (half-faces oriented from one side, see disk_twist.h) is bounded by the arcs A1 and A2 (and
// possibly the mesh boundary). Zipping A2 into A1 twists D so that the holonomy of one edge e2
// of A2 becomes the identity: every edge of dD changes by the same transported element, so A2
// becomes regular and A1, parallel to it, gets the index I1 + I2. Unzipping twists D so that e2
// gets the index index4/4 about its own frame axis; A1 gets I1 - index4/4 when parallel. Only
// the matchings of D change (frames are left to Algorithm 5). Quarter-turn zips are unique
// (7.3.1); arcs of higher index are zipped by successive +-1/4 steps.
#pragma once
#include <string>
#include <vector>

#include "core/repair/edits/disk_twist.h"

namespace hexable {

struct TwistOutcome {
  bool ok = false;
  std::string failure;              // why the twist was refused (the field is then unchanged)
  std::vector<int> changed_edges;   // dD: the only edges whose type may have changed
};

// Twists D so that interior edge e (on dD) has holonomy `target` in the chart of the
// tetrahedron on the W side of D in its fan (started there, counter-clockwise).
TwistOutcome twist_disk_to(const TetMesh& m, OctField& f, const std::vector<int>& disk, int e, Oct target);

// Zip the arc through e2 into the other arc bounding D (target: identity at e2).
TwistOutcome zip_arc(const TetMesh& m, OctField& f, const std::vector<int>& disk, int e2);
// Unzip an arc of index index4/4 (+-1 for the generators) along e2 out of the arc bounding D.
TwistOutcome unzip_arc(const TetMesh& m, OctField& f, const std::vector<int>& disk, int e2, int index4);

// rot(axis, q) about the frame axis of chart t nearest to e's direction (a -> b), with the
// quarter turns chosen so that the edge type reads index4 (thesis eq. 5.1 sign convention).
Oct holonomy_for_index(const TetMesh& m, const OctField& f, int e, int t, int index4);

}  // namespace hexable
