#include "enumerate/vertex_types.h"

#include <algorithm>
#include <map>

#include "core/util/error.h"
#include "enumerate/growing_link.h"
#include "enumerate/triangulations.h"

namespace hexable::enumerate {

namespace {

std::vector<int> checked_set(std::vector<int> values, const char* what, int min_allowed, const char* why) {
  if (values.empty()) throw Error(std::string(what) + " valences: the set is empty");
  for (int v : values) {
    if (v <= 0) throw Error(std::string(what) + " valence " + std::to_string(v) + ": a valence must be positive");
    if (v < min_allowed) throw Error(std::string(what) + " valence " + std::to_string(v) + ": " + why);
    if (v > kMaxValenceOption)
      throw Error(std::string(what) + " valence " + std::to_string(v) + " is above the supported " +
                  std::to_string(kMaxValenceOption));
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::string make_id(char prefix, int index, int count) {
  const int width = std::max(prefix == 'I' ? 2 : 3, static_cast<int>(std::to_string(count).size()));
  std::string digits = std::to_string(index);
  return prefix + std::string(width - std::min<int>(width, static_cast<int>(digits.size())), '0') + digits;
}

// Sorts the links (by hexahedra, then vertices, then code), names them and finds mirrors.
VertexTypeList tabulate(VertexKind kind, VertexTypeConvention convention, std::vector<VertexLink> links) {
  struct Item {
    int tris, verts;
    LinkCode code;
    VertexLink link;
  };
  std::vector<Item> items;
  for (auto& l : links) {
    LinkCode code = oriented_code(l);
    items.push_back({static_cast<int>(l.triangles.size()), l.num_vertices, std::move(code), std::move(l)});
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return std::tie(a.tris, a.verts, a.code) < std::tie(b.tris, b.verts, b.code);
  });
  const int count = static_cast<int>(items.size());
  const char prefix = kind == VertexKind::interior ? 'I' : 'B';
  std::map<LinkCode, std::string> id_of;
  for (int i = 0; i < count; ++i) id_of[items[i].code] = make_id(prefix, i + 1, count);

  VertexTypeList list{kind, std::move(convention), {}};
  for (int i = 0; i < count; ++i) {
    const Item& it = items[i];
    LinkRotation rot;
    build_link_rotation(it.link, rot);
    VertexTypeEntry e;
    e.id = id_of[it.code];
    e.num_hexahedra = it.tris;
    e.triangles = it.link.triangles;
    e.boundary = rot.boundary_cycle();
    for (int x = 0; x < rot.num_vertices; ++x) e.valence.push_back(rot.valence[x]);
    if (kind == VertexKind::interior)
      for (int d : list.convention.interior_valences)
        e.signature.push_back(static_cast<int>(std::count(e.valence.begin(), e.valence.end(), d)));
    e.mirror_of = id_of.at(oriented_code(mirror_link(it.link)));
    e.hopf_poincare_eighths = hopf_poincare_eighths(kind, it.tris);
    list.types.push_back(std::move(e));
  }
  return list;
}

}  // namespace

EnumerationBounds checked_bounds(const EnumerationBounds& bounds) {
  EnumerationBounds b;
  b.interior_valences = checked_set(bounds.interior_valences, "interior", 3,
                                    "an interior link vertex (interior hex edge) is in at least 3 "
                                    "triangles of a simplicial link");
  b.boundary_valences = checked_set(bounds.boundary_valences, "boundary", 1, "");
  if (bounds.max_hexahedra < 1)
    throw Error("max hexahedra " + std::to_string(bounds.max_hexahedra) + ": must be at least 1");
  if (bounds.max_hexahedra > kMaxHexahedra)
    throw Error("max hexahedra " + std::to_string(bounds.max_hexahedra) + " is above the supported " +
                std::to_string(kMaxHexahedra) + " (the enumeration time grows exponentially)");
  b.max_hexahedra = bounds.max_hexahedra;
  return b;
}

VertexTypeList interior_types(const EnumerationBounds& bounds) {
  const EnumerationBounds b = checked_bounds(bounds);
  const ValenceSet d(b.interior_valences);
  VertexTypeConvention conv{b.interior_valences, {}, std::nullopt, MirrorImages::distinct};
  // Degrees <= 5: sum (6 - deg) = 12 allows at most 12 vertices, so 2*12 - 4 = 20 triangles.
  int max_triangles = 20;
  if (d.max() > 5) {
    conv.max_hexahedra = b.max_hexahedra;
    max_triangles = b.max_hexahedra;
  }
  return tabulate(VertexKind::interior, std::move(conv), sphere_triangulations(d, max_triangles));
}

VertexTypeList boundary_types(const EnumerationBounds& bounds) {
  const EnumerationBounds b = checked_bounds(bounds);
  VertexTypeConvention conv{b.interior_valences, b.boundary_valences, b.max_hexahedra, MirrorImages::distinct};
  return tabulate(VertexKind::boundary, std::move(conv),
                  disc_triangulations(ValenceSet(b.interior_valences), ValenceSet(b.boundary_valences),
                                      b.max_hexahedra));
}

int mirror_identified_count(const VertexTypeList& list) {
  int achiral = 0, chiral = 0;
  for (const auto& e : list.types) (e.achiral() ? achiral : chiral)++;
  return achiral + chiral / 2;
}

}  // namespace hexable::enumerate
