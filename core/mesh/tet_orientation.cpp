#include "core/mesh/tet_orientation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/mesh/tet_mesh.h"
#include "core/util/error.h"

namespace hexable {

namespace {

// Volumes clearly away from zero decide a tetrahedron's orientation by themselves under kFaces:
// a regular tetrahedron has vol / l^3 = 0.118; rounding coordinates to 6 digits moves a sliver
// of edge 1e-2 by about 1e-4 of that.
constexpr double kClearRelativeVolume = 1e-3;

double longest_edge(const std::vector<Vec3>& p, const std::array<int, 4>& t) {
  double l = 0;
  for (const auto& e : kTetEdge) {
    const Vec3 d = sub(p[t[e[0]]], p[t[e[1]]]);
    l = std::max(l, std::sqrt(dot(d, d)));
  }
  return l;
}

// Volume over the cube of the longest edge (0 for a tetrahedron shrunk to a point).
double relative_volume(const std::vector<Vec3>& p, const std::array<int, 4>& t) {
  const double l = longest_edge(p, t);
  if (!(l > 0)) return 0;
  return tet_signed_volume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) / (l * l * l);
}

// Parity of the cyclic order of half-face (t, i) against its sorted vertices: two tetrahedra
// listed consistently see a shared face with different parities.
bool face_parity(const std::array<int, 4>& t, int i) {
  const int a = t[kTetFace[i][0]], b = t[kTetFace[i][1]], c = t[kTetFace[i][2]];
  return ((a > b) + (a > c) + (b > c)) % 2 != 0;
}

struct FaceKey {
  std::array<int, 3> v;
  int h;  // 4 * tet + local face
};

// Per tetrahedron, whether to swap two vertices: the tetrahedra of clear volume by its sign,
// the others by a breadth-first walk across shared faces from them (from their listed order
// where a component has none).
std::vector<char> flips_from_faces(const std::vector<Vec3>& p, const std::vector<std::array<int, 4>>& tets) {
  const int n = static_cast<int>(tets.size());
  std::vector<FaceKey> keys(4 * static_cast<std::size_t>(n));
  for (int h = 0; h < 4 * n; ++h) {
    const auto& t = tets[h / 4];
    keys[h] = {{t[kTetFace[h % 4][0]], t[kTetFace[h % 4][1]], t[kTetFace[h % 4][2]]}, h};
    std::sort(keys[h].v.begin(), keys[h].v.end());
  }
  std::sort(keys.begin(), keys.end(), [](const FaceKey& a, const FaceKey& b) { return a.v != b.v ? a.v < b.v : a.h < b.h; });
  std::vector<int> across(4 * static_cast<std::size_t>(n), -1);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i)
    if (keys[i].v == keys[i + 1].v && (i + 2 == keys.size() || keys[i + 2].v != keys[i].v) &&
        (i == 0 || keys[i - 1].v != keys[i].v)) {
      across[keys[i].h] = keys[i + 1].h;
      across[keys[i + 1].h] = keys[i].h;
    }
  std::vector<char> flip(n, 0), done(n, 0);
  std::vector<int> queue;
  for (int t = 0; t < n; ++t) {
    const double q = relative_volume(p, tets[t]);
    if (std::abs(q) > kClearRelativeVolume) flip[t] = q < 0, done[t] = 1, queue.push_back(t);
  }
  for (int seed = 0;; ++seed) {
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const int t = queue[k];
      for (int i = 0; i < 4; ++i) {
        const int o = across[4 * t + i];
        if (o < 0 || done[o / 4]) continue;
        const int u = o / 4;
        flip[u] = (flip[t] ^ face_parity(tets[t], i) ^ face_parity(tets[u], o % 4)) == 0;
        done[u] = 1;
        queue.push_back(u);
      }
    }
    while (seed < n && done[seed]) ++seed;
    if (seed >= n) break;
    done[seed] = 1;
    queue.assign(1, seed);
  }
  return flip;
}

std::string volume_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

bool is_degenerate_tet(const std::vector<Vec3>& points, const std::array<int, 4>& t) {
  return !(relative_volume(points, t) > kZeroRelativeVolume);
}

std::vector<int> degenerate_tets(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets) {
  std::vector<int> out;
  for (int t = 0; t < static_cast<int>(tets.size()); ++t)
    if (is_degenerate_tet(points, tets[t])) out.push_back(t);
  return out;
}

void orient_tets(const std::vector<Vec3>& points, std::vector<std::array<int, 4>>& tets, TetOrientation how,
                 std::vector<std::string>* warnings) {
  const int n = static_cast<int>(tets.size());
  std::vector<char> flip(n, 0);
  if (how == TetOrientation::kFaces) flip = flips_from_faces(points, tets);
  for (int t = 0; t < n && how == TetOrientation::kGeometry; ++t) {
    const double q = relative_volume(points, tets[t]);
    if (!(std::abs(q) > kZeroRelativeVolume))
      throw Error(tet_name(t) + ": zero volume (vertices " + vert_name(tets[t][0]) + " " + vert_name(tets[t][1]) +
                  " " + vert_name(tets[t][2]) + " " + vert_name(tets[t][3]) + ")");
    flip[t] = q < 0;
  }
  int flipped = 0, first_flipped = -1;
  for (int t = 0; t < n; ++t)
    if (flip[t]) {
      std::swap(tets[t][2], tets[t][3]);
      if (flipped++ == 0) first_flipped = t;
    }
  if (!warnings) return;
  if (flipped > 0)
    warnings->push_back(std::to_string(flipped) + " negatively oriented tetrahedra reordered (first: " +
                        tet_name(first_flipped) + ")");
  const std::vector<int> bad = degenerate_tets(points, tets);
  if (bad.empty()) return;
  std::string first;
  for (std::size_t k = 0; k < bad.size() && k < 3; ++k) {
    const auto& t = tets[bad[k]];
    first += (k ? ", " : "") + tet_name(bad[k]) + " (volume " +
             volume_text(tet_signed_volume(points[t[0]], points[t[1]], points[t[2]], points[t[3]])) + ")";
  }
  warnings->push_back(std::to_string(bad.size()) +
                      " tetrahedra of zero or negative volume kept, oriented by their faces (first: " + first + ")");
}

}  // namespace hexable
