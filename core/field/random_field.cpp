#include "core/field/random_field.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/hex_to_tet.h"
#include "core/util/random.h"

namespace hexable {

namespace {
Vec3 random_unit_vector(Rng& rng) {
  const double z = rng.uniform(-1, 1), phi = rng.uniform(0, 2 * M_PI);
  const double r = std::sqrt(1 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}
}  // namespace

Vec3 tet_centroid(const TetMesh& m, int t) {
  Vec3 c = {0, 0, 0};
  for (int v : m.tets[t])
    for (int k = 0; k < 3; ++k) c[k] += m.points[v][k] / 4;
  return c;
}

std::vector<Quat> uniform_random_frames(int num_tets, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Quat> q(num_tets);
  for (auto& x : q) x = random_unit_quaternion(rng);
  return q;
}

std::vector<Quat> smooth_random_frames(const TetMesh& m, std::uint64_t seed) {
  Rng rng(seed);
  Vec3 lo = m.points.empty() ? Vec3{0, 0, 0} : m.points[0], hi = lo;
  for (const Vec3& p : m.points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  double size = 0;
  for (int k = 0; k < 3; ++k) size = std::max(size, hi[k] - lo[k]);
  if (!(size > 0)) size = 1;
  struct Wave {
    Vec3 freq, amp;
    double phase;
  };
  Wave waves[3];
  for (Wave& w : waves) {
    const Vec3 dir = random_unit_vector(rng), axis = random_unit_vector(rng);
    const double periods = rng.uniform(1, 2), amplitude = rng.uniform(0, M_PI / 3);
    for (int k = 0; k < 3; ++k) {
      w.freq[k] = 2 * M_PI * periods * dir[k] / size;
      w.amp[k] = amplitude * axis[k];
    }
    w.phase = rng.uniform(0, 2 * M_PI);
  }
  const Quat base = random_unit_quaternion(rng);
  std::vector<Quat> q(m.num_tets());
  for (int t = 0; t < m.num_tets(); ++t) {
    const Vec3 c = tet_centroid(m, t);
    Vec3 r = {0, 0, 0};
    for (const Wave& w : waves) {
      const double s = std::sin(w.freq[0] * c[0] + w.freq[1] * c[1] + w.freq[2] * c[2] + w.phase);
      for (int k = 0; k < 3; ++k) r[k] += s * w.amp[k];
    }
    const double angle = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const Vec3 axis = angle > 0 ? Vec3{r[0] / angle, r[1] / angle, r[2] / angle} : Vec3{1, 0, 0};
    q[t] = quat_mul(axis_angle_quat(axis, angle), base);
  }
  return q;
}

std::vector<Quat> perturbed_frames(std::vector<Quat> frames, double max_angle, std::uint64_t seed) {
  Rng rng(seed);
  for (Quat& q : frames) {
    const Vec3 axis = random_unit_vector(rng);
    q = quat_mul(axis_angle_quat(axis, rng.uniform(0, max_angle)), q);
  }
  return frames;
}

PerturbedHexField perturbed_hex_field(const HexMesh& cells, double max_angle, std::uint64_t seed) {
  const HexSplit s = split_hexes(cells.points, cells.hexes);
  PerturbedHexField out{s.mesh, field_from_frames(s.mesh, s.frames), {}};
  Rng rng(seed);
  std::vector<Oct> g(s.mesh.num_tets());
  for (Oct& x : g) x = Oct::from_id(rng.below(Oct::order));
  out.field = change_gauge(s.mesh, out.exact, g);
  out.field.frames = perturbed_frames(out.field.frames, max_angle, rng.fork());
  return out;
}

}  // namespace hexable
