#include "core/field/frames/forced_disagreements.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/error.h"

namespace hexable {

namespace {

double angle_deg(const Vec3& a, const Vec3& b) {
  const double c = dot(a, b) / std::sqrt(dot(a, a) * dot(b, b));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

double forced_angle_deg(const TetAlignment& i, const TetAlignment& j, Oct r) {
  double bound = 0;
  for (const AxisConstraint& ai : i.span()) {
    const Dir image = r.apply(make_dir(ai.axis, 1));  // R e_a = s e_c
    const int c = dir_axis(image), s = dir_sign(image);
    for (const AxisConstraint& bj : j.span()) {
      const Vec3 target = {s * bj.direction[0], s * bj.direction[1], s * bj.direction[2]};
      // The image axis aligned to d_j (its direction known), or another axis: orthogonal to d_j.
      bound = std::max(bound, c == bj.axis ? angle_deg(ai.direction, target)
                                           : std::abs(90 - angle_deg(ai.direction, bj.direction)));
    }
  }
  return bound;
}

std::vector<int> forced_disagreements(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c) {
  std::vector<int> out;
  if (c.tets.empty()) return out;
  if (static_cast<int>(c.tets.size()) != m.num_tets())
    throw Error("forced_disagreements: alignments of " + std::to_string(c.tets.size()) + " tetrahedra for a mesh of " +
                std::to_string(m.num_tets()));
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] > h && forced_face(m, matching, c, h)) out.push_back(h);
  return out;
}

bool forced_face(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c, int h) {
  const TetAlignment &i = c.tets[h / 4], &j = c.tets[m.opposite[h] / 4];
  return i.count > 0 && j.count > 0 && forced_angle_deg(i, j, matching[h]) > kCellCircumradiusDeg + kForcedMarginDeg;
}

}  // namespace hexable
