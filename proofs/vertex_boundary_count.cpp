// Thesis 2.1.3: boundary hex vertices with boundary edge valences 1..4, interior edge valences
// 3..5 and fewer than 9 hexahedra are "237 topologically different" types. The enumeration gives
// 237 exactly when mirror images count as distinct types, the regular boundary vertex counts,
// and "fewer than 9" means H = 8 (docs/vertex_types.md). 237 is the thesis's figure; 151, the
// count with mirror images identified, is derived here without the enumeration's own codes: an
// orientation-preserving isomorphism search by brute force (oriented_isomorphic) finds each
// type's mirror partner and the achiral types, and mirroring pairs up the rest, so the classes
// number (237 + achiral) / 2.
#include <algorithm>
#include <map>
#include <queue>
#include <set>

#include "core/topology/vertex_type_table.h"
#include "enumerate/vertex_types.h"
#include "proofs/harness/claim.h"

namespace {

using hexable::VertexLink;
using Dart = std::pair<int, int>;

// Per dart u -> v, the third vertex of the triangle (u, v, w) on its left.
std::map<Dart, int> darts(const VertexLink& s) {
  std::map<Dart, int> third;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) third[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
  return third;
}

// Whether a vertex bijection maps the oriented triangles of `a` onto those of `b`: for each
// image of one dart of `a`, the map is forced triangle by triangle across shared edges.
bool oriented_isomorphic(const VertexLink& a, const VertexLink& b) {
  if (a.num_vertices != b.num_vertices || a.triangles.size() != b.triangles.size()) return false;
  const auto da = darts(a), db = darts(b);
  const Dart first = da.begin()->first;
  for (const auto& [image, unused] : db) {
    std::vector<int> f(a.num_vertices, -1);
    std::vector<char> used(b.num_vertices, 0);
    f[first.first] = image.first;
    f[first.second] = image.second;
    used[image.first] = used[image.second] = 1;
    std::set<Dart> done;
    std::queue<Dart> todo;
    todo.push(first);
    bool ok = true;
    while (ok && !todo.empty()) {
      const auto [u, v] = todo.front();
      todo.pop();
      if (!done.insert({u, v}).second) continue;
      const auto ia = da.find({u, v});
      const auto ib = db.find({f[u], f[v]});
      if (ia == da.end() || ib == db.end()) {
        ok = (ia == da.end()) == (ib == db.end());  // a disc boundary edge maps to one
        continue;
      }
      const int w = ia->second, x = ib->second;
      if (f[w] < 0 && !used[x]) {
        f[w] = x;
        used[x] = 1;
      }
      ok = f[w] == x;
      for (const Dart d : {Dart{v, w}, Dart{w, u}, Dart{v, u}, Dart{w, v}, Dart{u, w}}) todo.push(d);
    }
    for (const auto& t : a.triangles) {
      if (!ok) break;
      const auto ib = db.find({f[t[0]], f[t[1]]});
      ok = ib != db.end() && ib->second == f[t[2]];
    }
    if (ok) return true;
  }
  return false;
}

VertexLink mirrored(const VertexLink& s) {
  VertexLink m{s.num_vertices, {}};
  for (const auto& t : s.triangles) m.triangles.push_back({t[0], t[2], t[1]});
  return m;
}

}  // namespace

HEXABLE_CLAIM(vertex_boundary_count,
              "there are 237 boundary vertex types (B={1..4}, D={3,4,5}, H=8) with mirror images "
              "distinct, 151 with mirror images identified; the checked-in table is the enumeration",
              "thesis 2.1.3 ([LZC+18])", false) {
  namespace en = hexable::enumerate;
  const auto fresh = en::boundary_types({});
  const int distinct = static_cast<int>(fresh.types.size());
  const int identified = en::mirror_identified_count(fresh);
  v.check(distinct == 237, "mirror-distinct count " + std::to_string(distinct) + ", not the thesis's 237");
  std::map<std::string, VertexLink> link_of;
  for (const auto& e : fresh.types) link_of[e.id] = e.link();
  int achiral = 0;
  for (const auto& e : fresh.types) {
    const VertexLink m = mirrored(e.link());
    const bool self = oriented_isomorphic(m, e.link());
    achiral += self;
    v.check(self == e.achiral(), e.id + (self ? " is" : " is not") + " its own mirror image, its entry says otherwise");
    const auto partner = link_of.find(e.mirror_of);
    v.check(partner != link_of.end() && oriented_isomorphic(m, partner->second),
            e.id + ": its mirror image is not the type " + e.mirror_of + " it names");
  }
  v.check(identified == (distinct + achiral) / 2,
          "mirror-identified count " + std::to_string(identified) + ", not (" + std::to_string(distinct) + " + " +
              std::to_string(achiral) + " achiral) / 2");
  v.note("H=8, mirror images distinct: " + std::to_string(distinct) + "; identified: " + std::to_string(identified) +
         " = (" + std::to_string(distinct) + " + " + std::to_string(achiral) + " achiral) / 2");
  std::map<int, int> per_t;
  int regular = 0;
  for (const auto& e : fresh.types) {
    ++per_t[e.num_hexahedra];
    // The regular boundary vertex: 4 hexahedra around one interior edge of valence 4.
    if (e.num_hexahedra == 4 && e.valence.size() == 5 &&
        std::count(e.valence.begin(), e.valence.end(), 4) == 1)
      ++regular;
  }
  v.check(regular == 1, "the regular boundary vertex is not in the table exactly once");
  std::string line = "types by hexahedra:";
  for (const auto& [t, c] : per_t) line += " " + std::to_string(t) + ":" + std::to_string(c);
  v.note(line);
  // The other readings of the thesis's sentence give other numbers.
  en::EnumerationBounds seven;
  seven.max_hexahedra = 7;
  const auto h7 = en::boundary_types(seven);
  v.note("other conventions: without the regular vertex " + std::to_string(distinct - 1) + "; H=7 (\"fewer than 8\") " + std::to_string(h7.types.size()) + " distinct / " +
         std::to_string(en::mirror_identified_count(h7)) + " identified");
  const auto table = hexable::VertexTypeTable::load(ctx.data_dir + "/vertex_types");
  v.check(hexable::vertex_type_list_json(table.boundary()) == hexable::vertex_type_list_json(fresh),
          "data/vertex_types/boundary.json differs from the fresh enumeration");
}
