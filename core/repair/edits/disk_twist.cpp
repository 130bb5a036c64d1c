#include "core/repair/edits/disk_twist.h"

#include "core/field/edge_type.h"

#include <algorithm>
#include <queue>
#include <utility>

namespace hexable {

std::array<int, 3> half_face_edges(const TetMesh& m, int h) {
  const int t = h / 4, opp = h % 4;
  std::array<int, 3> out{};
  int n = 0;
  for (int k = 0; k < 6; ++k)
    if (kTetEdge[k][0] != opp && kTetEdge[k][1] != opp) out[n++] = m.tet_edges[t][k];
  return out;
}

int oriented_half_face(const TetMesh& m, int a, int b, int c) {
  const int h = find_face(m, a, b, c);
  if (h < 0) return -1;
  for (int x : {h, m.opposite[h]}) {
    if (x < 0) continue;
    const auto v = m.half_face_vertices(x);
    for (int r = 0; r < 3; ++r)
      if (v[r] == a && v[(r + 1) % 3] == b && v[(r + 2) % 3] == c) return x;
  }
  return -1;
}

namespace {

// (edge, disk index) pairs sorted by edge: the disk faces around each edge.
std::vector<std::pair<int, int>> edge_incidence(const TetMesh& m, const std::vector<int>& disk) {
  std::vector<std::pair<int, int>> inc;
  for (int i = 0; i < static_cast<int>(disk.size()); ++i)
    for (int e : half_face_edges(m, disk[i])) inc.emplace_back(e, i);
  std::sort(inc.begin(), inc.end());
  return inc;
}

// Walks the fan of e from the W-side tetrahedron of half-face `from` to that of `to` without
// crossing `from`; returns the transport (chart of from's tet -> chart of to's tet) or fails.
bool w_side_transport(const TetMesh& m, const OctField& f, int e, int from, int to, Oct& out,
                      std::string& why) {
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  const bool closed = !m.edge_boundary[e];
  int pos = -1;
  bool forward = false;
  for (int k = 0; k < n; ++k) {
    if (fan.exits[k] == from) pos = k, forward = false;  // crossing `from` goes forward
    if (fan.exits[k] == m.opposite[from]) pos = (k + 1) % n, forward = true;
  }
  if (pos < 0) {
    why = half_face_name(from) + " is not in the fan of " + edge_name(e);
    return false;
  }
  Oct r = Oct::identity();
  for (int steps = 0; steps < n; ++steps) {
    if (forward) {
      if (!closed && pos == n - 1) break;
      const int x = fan.exits[pos];
      if (x == to) return out = r, true;
      if (m.opposite[x] == to) break;
      r = f.matching[x] * r;
      pos = (pos + 1) % n;
    } else {
      if (!closed && pos == 0) break;
      const int prev = (pos + n - 1) % n;
      const int x = m.opposite[fan.exits[prev]];
      if (x == to) return out = r, true;
      if (fan.exits[prev] == to) break;
      r = f.matching[x] * r;
      pos = prev;
    }
  }
  why = "the disk faces " + half_face_name(from) + " and " + half_face_name(to) + " at " + edge_name(e) +
        " are not oriented from one side";
  return false;
}

}  // namespace

DiskSection disk_section(const TetMesh& m, const OctField& f, const std::vector<int>& disk, int ref, Oct h_ref) {
  DiskSection s;
  s.half_faces = disk;
  s.h.assign(disk.size(), Oct::identity());
  const int n = static_cast<int>(disk.size());
  if (ref < 0 || ref >= n) {
    s.failure = "reference face out of range";
    return s;
  }
  std::vector<int> faces;
  for (int h : disk) {
    if (h < 0 || h >= m.num_half_faces() || m.opposite[h] < 0) {
      s.failure = half_face_name(h) + " is not an interior half-face";
      return s;
    }
    faces.push_back(std::min(h, m.opposite[h]));
  }
  std::sort(faces.begin(), faces.end());
  if (std::adjacent_find(faces.begin(), faces.end()) != faces.end()) {
    s.failure = "a face appears twice in the disk";
    return s;
  }
  const auto inc = edge_incidence(m, disk);
  std::vector<char> seen(n, 0);
  std::queue<int> todo;
  seen[ref] = 1;
  s.h[ref] = h_ref;
  todo.push(ref);
  while (!todo.empty()) {
    const int a = todo.front();
    todo.pop();
    for (int e : half_face_edges(m, disk[a])) {
      auto lo = std::lower_bound(inc.begin(), inc.end(), std::make_pair(e, -1));
      auto hi = std::upper_bound(inc.begin(), inc.end(), std::make_pair(e, n));
      if (hi - lo > 2) {
        s.failure = edge_name(e) + " has " + std::to_string(hi - lo) + " disk faces in its fan (not a disk)";
        return s;
      }
      if (hi - lo < 2) continue;  // a boundary edge of the disk
      if (!m.edge_boundary[e] && !holonomy(m, f, e).is_identity()) {
        s.failure = "singular " + edge_name(e) + " lies inside the disk";
        return s;
      }
      const int b = lo->second == a ? (lo + 1)->second : lo->second;
      Oct r;
      if (!w_side_transport(m, f, e, disk[a], disk[b], r, s.failure)) return s;
      const Oct hb = r * s.h[a] * r.inverse();
      if (seen[b]) {
        if (!(s.h[b] == hb)) {
          s.failure = "the section does not close up at " + edge_name(e) +
                      ": a singularity touches the W side of the disk there";
          return s;
        }
        continue;
      }
      seen[b] = 1;
      s.h[b] = hb;
      todo.push(b);
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!seen[i]) {
      s.failure = "the disk is not connected: " + half_face_name(disk[i]) + " is not reached";
      return s;
    }
    for (int j = 0; j < i; ++j) {
      if (disk[i] / 4 == disk[j] / 4 && !(s.h[i] == s.h[j])) {
        s.failure = tet_name(disk[i] / 4) + " gets two different sections";
        return s;
      }
      if (disk[i] / 4 == m.opposite[disk[j]] / 4 || disk[j] / 4 == m.opposite[disk[i]] / 4) {
        s.failure = tet_name(disk[i] / 4) + " lies on both sides of the disk";
        return s;
      }
    }
  }
  return s;
}

void apply_disk_section(const TetMesh& m, OctField& f, const DiskSection& s) {
  for (std::size_t i = 0; i < s.half_faces.size(); ++i) {
    const int h = s.half_faces[i];
    set_matching(m, f, h, f.matching[h] * s.h[i].inverse());
  }
}

std::vector<int> disk_boundary_edges(const TetMesh& m, const std::vector<int>& disk) {
  const auto inc = edge_incidence(m, disk);
  std::vector<int> out;
  for (std::size_t i = 0; i < inc.size();) {
    std::size_t j = i;
    while (j < inc.size() && inc[j].first == inc[i].first) ++j;
    if (j - i == 1) out.push_back(inc[i].first);
    i = j;
  }
  return out;
}

}  // namespace hexable
