// The one-triangle unzip at a vertex shared by the polar-sector repairs of 7.3.3 (zipper nodes,
// strategy S3; constrained polar sectors): a regular streamline through v is unzipped into a
// +-1/4 pair across one interior triangle (v, x, y) whose edges at v are regular, by twisting it
// (disk_twist.h, R' = R h^-1) with a quarter turn h about one of the three frame axes of its
// chart -- the thesis's rot(u, -+pi/2) about the normal u of the sector to open, which a smooth
// field gives only approximately, is among the six. Triangles are visited in half-face order and
// must avoid feature faces, feature curves and the boundary; the first twist that `accept`
// approves, with the triangle's edges no less meshable than before, is kept. Otherwise the field
// is unchanged; `candidates` reports how many triangles were tried. An edge at v named in
// `movable` may be singular: its triangles then move it off v (the arc is re-routed through
// the triangle's third vertex), as constrained polar sectors need.
#pragma once
#include <functional>
#include <vector>

#include "core/repair/edits/repair_outcome.h"
#include "core/field/oct_field.h"

namespace hexable {

// accept(x, y): called with the twist applied; x, y the triangle's other vertices.
RepairOutcome unzip_triangle_at(const TetMesh& m, OctField& f, int v, const std::function<bool(int, int)>& accept,
                                const std::vector<int>& movable = {}, int* candidates = nullptr);

}  // namespace hexable
