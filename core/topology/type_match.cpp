#include "core/topology/type_match.h"

#include <algorithm>
#include <map>

namespace hexable {

namespace {

double det(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }

}  // namespace

std::vector<SingularLinkVertex> singular_link_vertices(const VertexTypeEntry& t) {
  std::vector<char> b(t.valence.size(), 0);
  for (int x : t.boundary) b[x] = 1;
  std::vector<SingularLinkVertex> out;
  for (int x = 0; x < static_cast<int>(t.valence.size()); ++x) {
    const int q = (b[x] ? 2 : 4) - t.valence[x];  // as edge_index4
    if (q != 0) out.push_back({x, static_cast<bool>(b[x]), q});
  }
  return out;
}

ClassKey class_key(const std::vector<SingularLinkVertex>& ls) {
  ClassKey k;
  for (const SingularLinkVertex& s : ls) k.emplace_back(s.boundary, s.index4);
  std::sort(k.begin(), k.end());
  return k;
}

ClassKey class_key(const std::vector<VisibleEdge>& edges) {
  ClassKey k;
  for (const VisibleEdge& s : edges) k.emplace_back(s.boundary, s.index4);
  std::sort(k.begin(), k.end());
  return k;
}

std::string class_string(const ClassKey& key) {
  std::map<std::pair<bool, int>, int> count;
  for (const auto& k : key) ++count[k];
  std::string out;
  for (const auto& [k, n] : count)
    out += (out.empty() ? "" : ", ") + std::string(k.first ? "boundary " : "interior ") +
           eighths_to_string(2 * k.second) + " x" + std::to_string(n);
  return out.empty() ? "none" : out;
}

TypeMatcher::TypeMatcher(const VertexTypeEntry& t, const std::vector<SingularLinkVertex>& ls,
                         const std::vector<VisibleEdge>& edges, const VisibleRing& ring)
    : t_(t), ls_(ls), se_(edges), ring_(ring), slot_(t.valence.size(), -1), match_(ls.size(), -1),
      used_(edges.size(), 0) {
  for (int i = 0; i < static_cast<int>(ls.size()); ++i) slot_[ls[i].x] = i;
}

bool TypeMatcher::assign(int i) {
  if (++steps_ > kMaxSteps) return false;
  if (i == static_cast<int>(ls_.size())) return boundary_order_fits();
  for (int s = 0; s < static_cast<int>(se_.size()); ++s) {
    if (used_[s] || se_[s].boundary != ls_[i].boundary || se_[s].index4 != ls_[i].index4) continue;
    match_[i] = s;
    used_[s] = 1;
    if (triangles_fit(ls_[i].x) && assign(i + 1)) return true;
    used_[s] = 0;
    match_[i] = -1;
  }
  return false;
}

// Every completed all-singular triangle at x: positive and empty.
bool TypeMatcher::triangles_fit(int x) const {
  for (const auto& tr : t_.triangles) {
    if (std::find(tr.begin(), tr.end(), x) == tr.end()) continue;
    if (slot_[tr[0]] < 0 || slot_[tr[1]] < 0 || slot_[tr[2]] < 0) continue;
    if (match_[slot_[tr[0]]] < 0 || match_[slot_[tr[1]]] < 0 || match_[slot_[tr[2]]] < 0) continue;
    const Vec3 &a = d(tr[0]), &b = d(tr[1]), &c = d(tr[2]);
    if (det(a, b, c) <= 0) return false;
    for (const VisibleEdge& s : se_) {
      const Vec3& w = s.dir;
      if (&w == &a || &w == &b || &w == &c) continue;
      if (det(a, b, w) > 0 && det(b, c, w) > 0 && det(c, a, w) > 0) return false;
    }
  }
  return true;
}

bool TypeMatcher::boundary_order_fits() const {
  const int L = static_cast<int>(t_.boundary.size());
  std::vector<int> seq, pos;  // reversed type order: counter-clockwise, with link positions
  for (int i = L - 1; i >= 0; --i) {
    const int x = t_.boundary[i];
    if (slot_[x] >= 0) seq.push_back(se_[match_[slot_[x]]].far), pos.push_back(L - 1 - i);
  }
  const std::size_t n = seq.size();
  if (n != ring_.fars.size()) return false;
  if (n == 0) return ring_.full_turn < 0 || ring_.full_turn == L;
  for (std::size_t r = 0; r < n; ++r) {
    bool ok = true;
    for (std::size_t i = 0; ok && i < n; ++i) ok = seq[(i + r) % n] == ring_.fars[i];
    for (std::size_t i = 0; ok && i < ring_.sectors.size(); ++i) {
      const int k = (pos[(i + r + 1) % n] - pos[(i + r) % n] + L) % L;
      ok = (k == 0 ? L : k) == ring_.sectors[i];
    }
    if (ok) return true;
  }
  return false;
}

}  // namespace hexable
