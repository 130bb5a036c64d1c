#include "core/topology/link_code.h"

#include <algorithm>
#include <array>

namespace hexable {

namespace {
constexpr int K = kMaxLinkVertices;
constexpr char kBoundaryMark = static_cast<char>(0xFE);
constexpr char kSeparator = static_cast<char>(0xFF);

// Code from the start dart u -> v, read in the orientation (reversed when `rev`). Compared on
// the fly with `best`: returns false as soon as it exceeds `best` (it is then incomplete).
// `labels` receives the labelling when the code is not larger.
bool code_from(const LinkRotation& rot, int u, int v, bool rev, const LinkCode& best, LinkCode& out,
               std::array<std::int8_t, K>& labels) {
  const auto& turn = rev ? rot.pred : rot.succ;
  const auto& start_of_fan = rev ? rot.last : rot.first;
  const int n = rot.num_vertices;
  std::array<std::int8_t, K> order, parent;
  std::fill_n(labels.begin(), n, std::int8_t{-1});
  labels[u] = 0;
  labels[v] = 1;
  order[0] = static_cast<std::int8_t>(u);
  order[1] = static_cast<std::int8_t>(v);
  parent[u] = static_cast<std::int8_t>(v);
  parent[v] = static_cast<std::int8_t>(u);
  int count = 2;
  out.clear();
  bool smaller = best.empty();
  auto emit = [&](char c) {
    if (!smaller) {
      const char b = best[out.size()];
      if (static_cast<unsigned char>(c) > static_cast<unsigned char>(b)) return false;
      if (c != b) smaller = true;
    }
    out.push_back(c);
    return true;
  };
  for (int i = 0; i < n; ++i) {
    if (i == count) return false;  // not connected; cannot happen after build_link_rotation
    const int x = order[i];
    int a = parent[x];
    if (start_of_fan[x] >= 0) {
      a = start_of_fan[x];
      if (!emit(kBoundaryMark)) return false;
    }
    const int fan_start = a;
    while (a >= 0) {
      if (labels[a] < 0) {
        labels[a] = static_cast<std::int8_t>(count);
        order[count++] = static_cast<std::int8_t>(a);
        parent[a] = static_cast<std::int8_t>(x);
      }
      if (!emit(static_cast<char>(labels[a]))) return false;
      a = turn[x * K + a];
      if (a == fan_start) break;
    }
    if (!emit(kSeparator)) return false;
  }
  return true;
}
}  // namespace

const char* mirror_images_name(MirrorImages m) {
  return m == MirrorImages::distinct ? "distinct" : "identified";
}

CanonicalLink canonical_link(const LinkRotation& rot, MirrorImages mirror) {
  const int n = rot.num_vertices;
  const bool disc = rot.shape == LinkShape::disc;
  // The admissible start darts (u, v, reversed) and, among them, those with the smallest
  // (valence u, valence v). In the reversed orientation a disc's boundary runs u -> last[u].
  struct Dart {
    std::int8_t u, v;
    bool rev;
  };
  std::array<Dart, 2 * K * 6> darts;  // a sphere has at most 6n - 12 darts per orientation
  int num_darts = 0, best_key = 1 << 30;
  const int sides = mirror == MirrorImages::identified ? 2 : 1;
  for (int r = 0; r < sides; ++r)
    for (int u = 0; u < n; ++u)
      for (int v = 0; v < n; ++v) {
        const bool rev = r == 1;
        const bool dart = disc ? (rev ? rot.last[u] : rot.first[u]) == v : rot.next(u, v) >= 0;
        if (!dart) continue;
        const int key = rot.valence[u] * 64 + rot.valence[v];
        if (key > best_key) continue;
        if (key < best_key) num_darts = 0;
        best_key = key;
        darts[num_darts++] = {static_cast<std::int8_t>(u), static_cast<std::int8_t>(v), rev};
      }
  CanonicalLink result;
  LinkCode trial;
  std::array<std::int8_t, K> labels, best_labels;
  for (int d = 0; d < num_darts; ++d) {
    const Dart& s = darts[d];
    if (!code_from(rot, s.u, s.v, s.rev, result.code, trial, labels)) continue;
    if (result.code.empty() || trial < result.code) {
      std::swap(result.code, trial);
      best_labels = labels;
      result.mirrored = s.rev;
    }
  }
  result.new_label.assign(best_labels.begin(), best_labels.begin() + n);
  return result;
}

VertexLink relabel_link(const VertexLink& link, const std::vector<int>& new_label, bool mirrored) {
  VertexLink out;
  out.num_vertices = link.num_vertices;
  for (const auto& t : link.triangles) {
    std::array<int, 3> r{new_label[t[0]], new_label[t[1]], new_label[t[2]]};
    if (mirrored) std::swap(r[1], r[2]);
    std::rotate(r.begin(), std::min_element(r.begin(), r.end()), r.end());
    out.triangles.push_back(r);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

VertexLink mirror_link(const VertexLink& link) {
  VertexLink out = link;
  for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

}  // namespace hexable
