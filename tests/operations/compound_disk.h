// A field with interior compound edges, for the step-(1) repairs of thesis 7.3.2 (collapse and
// split both apply to them).
#pragma once
#include <gtest/gtest.h>

#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/operations/disk_twist.h"
#include "tests/operations/feature_cube.h"

namespace hexable::test {

// Two triangles (c, f, p) and (c, p, g) of the hexahedron [1, 2]^3 of a 4x4x4 split grid (c its
// centre, f and g the centres of its faces z == 2 and x == 2, p = (2, 2, 2)), twisted by a
// compound element: the four edges of the disk boundary become compound, the inner {c, p} stays
// regular.
struct CompoundDisk {
  HexSplit s = [] {
    const HexMesh h = structured_grid(4, 4, 4);
    return split_hexes(h.points, h.hexes);
  }();
  TetMesh m = s.mesh;
  OctField f = field_from_frames(m, s.frames);
  int c = vertex_at(m, {1.5, 1.5, 1.5}), fz = vertex_at(m, {1.5, 1.5, 2}), p = vertex_at(m, {2, 2, 2}),
      gx = vertex_at(m, {2, 1.5, 1.5});
  CompoundDisk() {
    const std::vector<int> disk = {oriented_half_face(m, c, fz, p), oriented_half_face(m, c, p, gx)};
    const DiskSection d = disk_section(m, f, disk, 0, Oct::from_id(12));
    EXPECT_TRUE(d.failure.empty()) << d.failure;
    apply_disk_section(m, f, d);
  }
};

}  // namespace hexable::test
