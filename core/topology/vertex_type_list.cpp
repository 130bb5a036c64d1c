#include "core/topology/vertex_type_list.h"

#include <nlohmann/json.hpp>
#include <numeric>

#include "core/util/error.h"

namespace hexable {

namespace {
using nlohmann::ordered_json;

[[noreturn]] void bad(const std::string& file, const std::string& where, const std::string& what) {
  throw Error(file + ": " + where + (where.empty() ? "" : ": ") + what);
}

std::vector<int> int_array(const nlohmann::json& j, const char* key, const std::string& file,
                           const std::string& where) {
  if (!j.contains(key) || !j[key].is_array()) bad(file, where, std::string("'") + key + "' must be an array");
  std::vector<int> out;
  for (const auto& x : j[key]) {
    if (!x.is_number_integer()) bad(file, where, std::string("'") + key + "' must hold integers");
    out.push_back(x.get<int>());
  }
  return out;
}

std::string string_field(const nlohmann::json& j, const char* key, const std::string& file,
                         const std::string& where) {
  if (!j.contains(key) || !j[key].is_string()) bad(file, where, std::string("'") + key + "' must be a string");
  return j[key].get<std::string>();
}

ordered_json entry_json(const VertexTypeList& list, const VertexTypeEntry& e) {
  ordered_json j;
  j["id"] = e.id;
  j["num_hexahedra"] = e.num_hexahedra;
  if (list.kind == VertexKind::interior) j["signature"] = e.signature;
  j["triangles"] = e.triangles;
  j["boundary"] = e.boundary;
  j["valence"] = e.valence;
  j["mirror_of"] = e.mirror_of;
  j["hopf_poincare_term"] = eighths_to_string(e.hopf_poincare_eighths);
  return j;
}
}  // namespace

const char* vertex_kind_name(VertexKind k) { return k == VertexKind::interior ? "interior" : "boundary"; }

VertexLink VertexTypeEntry::link() const {
  return VertexLink{static_cast<int>(valence.size()), triangles};
}

int hopf_poincare_eighths(VertexKind kind, int num_hexahedra) {
  return kind == VertexKind::interior ? 8 - num_hexahedra : 4 - num_hexahedra;
}

std::string eighths_to_string(int eighths) {
  const int g = std::gcd(eighths, 8);
  const int num = eighths / g, den = 8 / g;
  return den == 1 ? std::to_string(num) : std::to_string(num) + "/" + std::to_string(den);
}

VertexTypeList parse_vertex_type_list(const std::string& text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    bad(file, "", std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) bad(file, "", "the top level must be an object");
  VertexTypeList list;
  const std::string kind = string_field(j, "kind", file, "");
  if (kind == "interior")
    list.kind = VertexKind::interior;
  else if (kind == "boundary")
    list.kind = VertexKind::boundary;
  else
    bad(file, "", "'kind' must be \"interior\" or \"boundary\", not \"" + kind + "\"");

  if (!j.contains("convention") || !j["convention"].is_object()) bad(file, "", "'convention' must be an object");
  const auto& c = j["convention"];
  list.convention.interior_valences = int_array(c, "interior_valences", file, "convention");
  list.convention.boundary_valences = int_array(c, "boundary_valences", file, "convention");
  if (!c.contains("max_hexahedra")) bad(file, "convention", "'max_hexahedra' is missing");
  if (c["max_hexahedra"].is_number_integer())
    list.convention.max_hexahedra = c["max_hexahedra"].get<int>();
  else if (!c["max_hexahedra"].is_null())
    bad(file, "convention", "'max_hexahedra' must be an integer or null");
  const std::string mirror = string_field(c, "mirror_images", file, "convention");
  if (mirror == "distinct")
    list.convention.mirror_images = MirrorImages::distinct;
  else if (mirror == "identified")
    list.convention.mirror_images = MirrorImages::identified;
  else
    bad(file, "convention", "'mirror_images' must be \"distinct\" or \"identified\"");

  if (!j.contains("types") || !j["types"].is_array()) bad(file, "", "'types' must be an array");
  for (std::size_t i = 0; i < j["types"].size(); ++i) {
    const auto& t = j["types"][i];
    const std::string at = "types[" + std::to_string(i) + "]";
    if (!t.is_object()) bad(file, at, "must be an object");
    VertexTypeEntry e;
    e.id = string_field(t, "id", file, at);
    const std::string where = "type " + e.id;
    if (!t.contains("num_hexahedra") || !t["num_hexahedra"].is_number_integer())
      bad(file, where, "'num_hexahedra' must be an integer");
    e.num_hexahedra = t["num_hexahedra"].get<int>();
    if (!t.contains("triangles") || !t["triangles"].is_array()) bad(file, where, "'triangles' must be an array");
    for (const auto& tri : t["triangles"]) {
      if (!tri.is_array() || tri.size() != 3) bad(file, where, "every triangle must have 3 vertices");
      std::array<int, 3> v{};
      for (int k = 0; k < 3; ++k) {
        if (!tri[k].is_number_integer()) bad(file, where, "triangle vertices must be integers");
        v[k] = tri[k].get<int>();
      }
      e.triangles.push_back(v);
    }
    e.boundary = int_array(t, "boundary", file, where);
    e.valence = int_array(t, "valence", file, where);
    if (list.kind == VertexKind::interior) e.signature = int_array(t, "signature", file, where);
    e.mirror_of = string_field(t, "mirror_of", file, where);
    const std::string hp = string_field(t, "hopf_poincare_term", file, where);
    e.hopf_poincare_eighths = hopf_poincare_eighths(list.kind, e.num_hexahedra);
    if (hp != eighths_to_string(e.hopf_poincare_eighths))
      bad(file, where, "hopf_poincare_term " + hp + " should be " + eighths_to_string(e.hopf_poincare_eighths) +
                           " for " + std::to_string(e.num_hexahedra) + " hexahedra (eq. 2.3)");
    list.types.push_back(std::move(e));
  }
  if (!j.contains("count") || !j["count"].is_number_integer() ||
      j["count"].get<long long>() != static_cast<long long>(list.types.size()))
    bad(file, "", "'count' must equal the number of types (" + std::to_string(list.types.size()) + ")");
  return list;
}

std::string vertex_type_list_json(const VertexTypeList& list) {
  ordered_json conv;
  conv["interior_valences"] = list.convention.interior_valences;
  conv["boundary_valences"] = list.convention.boundary_valences;
  conv["max_hexahedra"] = list.convention.max_hexahedra ? ordered_json(*list.convention.max_hexahedra) : ordered_json();
  conv["mirror_images"] = mirror_images_name(list.convention.mirror_images);
  std::string out = std::string("{\"kind\": \"") + vertex_kind_name(list.kind) + "\",\n \"convention\": " +
                    conv.dump() + ",\n \"count\": " + std::to_string(list.types.size()) + ",\n \"types\": [";
  for (std::size_t i = 0; i < list.types.size(); ++i)
    out += (i ? ",\n  " : "\n  ") + entry_json(list, list.types[i]).dump();
  out += "\n ]}\n";
  return out;
}

}  // namespace hexable
