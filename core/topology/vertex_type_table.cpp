#include "core/topology/vertex_type_table.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/util/error.h"

namespace hexable {

namespace {
constexpr int kHistogramValences = 20;  // valences 0..19 for boundary and interior vertices

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the vertex type table");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

std::size_t VertexTypeTable::HistogramHash::operator()(const Histogram& h) const {
  std::size_t x = 1469598103934665603ull;
  for (auto c : h) x = (x ^ c) * 1099511628211ull;
  return x;
}

VertexTypeTable VertexTypeTable::load(const std::string& dir) {
  const std::string fi = dir + "/interior.json", fb = dir + "/boundary.json";
  VertexTypeList interior = parse_vertex_type_list(read_file(fi), fi);
  VertexTypeList boundary = parse_vertex_type_list(read_file(fb), fb);
  if (interior.kind != VertexKind::interior) throw Error(fi + ": 'kind' must be \"interior\"");
  if (boundary.kind != VertexKind::boundary) throw Error(fb + ": 'kind' must be \"boundary\"");
  VertexTypeTable t;
  t.lists_ = {std::move(interior), std::move(boundary)};
  t.build_index(0, fi);
  t.build_index(1, fb);
  return t;
}

VertexTypeTable VertexTypeTable::from_lists(VertexTypeList interior, VertexTypeList boundary,
                                            const std::string& source) {
  VertexTypeTable t;
  t.lists_ = {std::move(interior), std::move(boundary)};
  t.build_index(0, source + " (interior)");
  t.build_index(1, source + " (boundary)");
  return t;
}

void VertexTypeTable::build_index(int which, const std::string& file) {
  const VertexTypeList& list = lists_[which];
  Index& index = index_[which];
  const bool disc = list.kind == VertexKind::boundary;
  for (int d : list.convention.interior_valences) {
    if (d < 1 || d >= kHistogramValences) throw Error(file + ": interior valence " + std::to_string(d) + " out of range");
    index.interior_ok[d] = true;
  }
  for (int b : list.convention.boundary_valences) {
    if (b < 1 || b >= kHistogramValences) throw Error(file + ": boundary valence " + std::to_string(b) + " out of range");
    index.boundary_ok[b] = true;
  }
  std::unordered_map<Histogram, int, HistogramHash> histogram_count;
  for (std::size_t i = 0; i < list.types.size(); ++i) {
    const VertexTypeEntry& e = list.types[i];
    const std::string where = file + ": type " + e.id + ": ";
    if (by_id_.count(e.id)) throw Error(where + "the id is used twice");
    by_id_[e.id] = {which, static_cast<int>(i)};
    LinkRotation rot;
    if (!build_link_rotation(e.link(), rot))
      throw Error(where + "the triangles are not an oriented sphere or disc");
    if ((rot.shape == LinkShape::disc) != disc)
      throw Error(where + "a " + vertex_kind_name(list.kind) + " type must be a " + (disc ? "disc" : "sphere"));
    if (rot.num_triangles != e.num_hexahedra) throw Error(where + "num_hexahedra differs from the triangle count");
    for (int x = 0; x < rot.num_vertices; ++x)
      if (rot.valence[x] != e.valence[x]) throw Error(where + "valence of vertex " + std::to_string(x) + " is wrong");
    if (rot.boundary_cycle().size() != e.boundary.size())
      throw Error(where + "'boundary' is not the boundary cycle");
    for (std::size_t k = 0; k < e.boundary.size(); ++k) {
      const int a = e.boundary[k], b = e.boundary[(k + 1) % e.boundary.size()];
      if (a < 0 || a >= rot.num_vertices || rot.first[a] != b)
        throw Error(where + "'boundary' is not the boundary cycle in orientation order");
    }
    if (!disc) {
      std::vector<int> sig;
      for (int d : list.convention.interior_valences)
        sig.push_back(static_cast<int>(std::count(e.valence.begin(), e.valence.end(), d)));
      if (sig != e.signature) throw Error(where + "'signature' does not count the valences of interior_valences");
    }
    Histogram h{};
    if (!histogram_of(rot, index, h)) throw Error(where + "a valence is outside the convention's bounds");
    if (list.convention.max_hexahedra && e.num_hexahedra > *list.convention.max_hexahedra)
      throw Error(where + "more hexahedra than max_hexahedra");
    const auto code = canonical_link(rot, list.convention.mirror_images).code;
    const auto [it, fresh] = index.by_code.emplace(code, static_cast<int>(i));
    if (!fresh) throw Error(where + "isomorphic to type " + list.types[it->second].id);
    index.max_triangles = std::max(index.max_triangles, e.num_hexahedra);
    ++histogram_count[h];
    if (list.convention.mirror_images == MirrorImages::identified || e.achiral())
      index.by_histogram[h] = static_cast<int>(i);
  }
  for (const auto& e : list.types)
    if (!by_id_.count(e.mirror_of)) throw Error(file + ": type " + e.id + ": mirror_of names no type");
  for (auto it = index.by_histogram.begin(); it != index.by_histogram.end();)
    it = histogram_count[it->first] == 1 ? std::next(it) : index.by_histogram.erase(it);
}

bool VertexTypeTable::histogram_of(const LinkRotation& rot, const Index& index, Histogram& h) {
  h.fill(0);
  for (int x = 0; x < rot.num_vertices; ++x) {
    const int val = rot.valence[x];
    if (val >= kHistogramValences) return false;
    if (rot.on_boundary(x)) {
      if (!index.boundary_ok[val]) return false;
      ++h[val];
    } else {
      if (!index.interior_ok[val]) return false;
      ++h[kHistogramValences + val];
    }
  }
  return true;
}

const VertexTypeEntry* VertexTypeTable::lookup(const VertexLink& link, bool shortcut) const {
  // Cheap rejections first: a link bigger than every table type is no type.
  const auto tris = link.triangles.size();
  if (tris == 0 || tris > static_cast<std::size_t>(std::max(index_[0].max_triangles, index_[1].max_triangles)))
    return nullptr;
  LinkRotation rot;
  if (!build_link_rotation(link, rot)) return nullptr;
  const int which = rot.shape == LinkShape::sphere ? 0 : 1;
  const Index& index = index_[which];
  if (rot.num_triangles > index.max_triangles) return nullptr;
  Histogram h;
  if (!histogram_of(rot, index, h)) return nullptr;
  const auto& types = lists_[which].types;
  if (shortcut) {
    const auto it = index.by_histogram.find(h);
    if (it != index.by_histogram.end()) return &types[it->second];
  }
  const auto it = index.by_code.find(canonical_link(rot, lists_[which].convention.mirror_images).code);
  return it == index.by_code.end() ? nullptr : &types[it->second];
}

std::optional<std::string> VertexTypeTable::classify(const VertexLink& link) const {
  const VertexTypeEntry* e = lookup(link, true);
  if (!e) return std::nullopt;
  return e->id;
}

const VertexTypeEntry* VertexTypeTable::classify_entry(const VertexLink& link) const { return lookup(link, true); }

const VertexTypeEntry* VertexTypeTable::classify_by_code(const VertexLink& link) const {
  return lookup(link, false);
}

const VertexTypeEntry* VertexTypeTable::find(const std::string& id) const {
  const auto it = by_id_.find(id);
  if (it == by_id_.end()) return nullptr;
  return &lists_[it->second.first].types[it->second.second];
}

}  // namespace hexable
