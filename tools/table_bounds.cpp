#include "tools/table_bounds.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/util/error.h"

namespace hexable::cli {
namespace {

// "3,4,5" -> {3, 4, 5}; "" -> {} (checked_bounds then reports the empty set).
std::vector<int> parse_valences(const std::string& text, const std::string& what) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b == std::string::npos) continue;
    item = item.substr(b, e - b + 1);
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size()) throw Error(what + " valences: '" + item + "' is not an integer");
    out.push_back(v);
  }
  return out;
}

// The larger table, enumerated in-process: a few tenths of a second up to H = 12, about what
// reading its JSON would cost, so it is not cached (docs/meshability.md).
struct WiderTable {
  enumerate::EnumerationBounds bounds;
  SignatureTable table;
  double seconds = 0;  // the enumeration
};

}  // namespace

bool TableBoundOptions::asked() const {
  for (const CLI::Option* o : given)
    if (o->count() > 0) return true;
  return false;
}

enumerate::EnumerationBounds TableBoundOptions::bounds() const {
  enumerate::EnumerationBounds b;
  b.interior_valences = parse_valences(interior, "interior");
  b.boundary_valences = parse_valences(boundary, "boundary");
  b.max_hexahedra = max_hexahedra;
  return enumerate::checked_bounds(b);
}

namespace {

// A usage error, before any work, for a value the enumeration would refuse: the bounds with this
// one value and the defaults for the others, checked as the enumeration checks them.
CLI::Validator bound_check(std::string TableBoundOptions::*text, bool hexahedra) {
  return CLI::Validator(
      [text, hexahedra](std::string& value) -> std::string {
        TableBoundOptions t;
        try {
          if (hexahedra) t.max_hexahedra = std::stoi(value);
          else t.*text = value;
          t.bounds();
        } catch (const std::logic_error&) {
          return "'" + value + "' is not an integer";
        } catch (const Error& e) {
          return e.what();
        }
        return "";
      },
      "");
}

}  // namespace

void add_table_bound_options(CLI::App& sub, TableBoundOptions& o, const std::string& what) {
  o.given = {
      sub.add_option("--interior-valences", o.interior, "Allowed valences of interior hex edges (D), comma-separated" + what)
          ->capture_default_str()
          ->check(bound_check(&TableBoundOptions::interior, false)),
      sub.add_option("--boundary-valences", o.boundary, "Allowed valences of boundary hex edges (B), comma-separated" + what)
          ->capture_default_str()
          ->check(bound_check(&TableBoundOptions::boundary, false)),
      sub.add_option("--max-hexahedra", o.max_hexahedra,
                     "At most this many hexahedra at a boundary vertex (H; max " +
                         std::to_string(enumerate::kMaxHexahedra) + ")" + what)
          ->capture_default_str()
          ->check(bound_check(nullptr, true))};
}

namespace {

nlohmann::ordered_json type_id(const SignatureTable& t, bool boundary, int type) {
  return type < 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(node_type_id(t, boundary, type));
}

}  // namespace

nlohmann::ordered_json miss_json(const NodeTypeMiss& m) {
  return {{"reason", type_miss_name(m.miss)}, {"hexahedra", m.hexahedra}, {"detail", m.detail}};
}

namespace {

WiderTable wider_table(const TableBoundOptions& o) {
  WiderTable w;
  w.bounds = o.bounds();
  const auto start = std::chrono::steady_clock::now();
  auto types = std::make_shared<const VertexTypeTable>(VertexTypeTable::from_lists(
      enumerate::interior_types(w.bounds), enumerate::boundary_types(w.bounds), "the enumerated larger table"));
  w.table = index_vertex_types(std::move(types));
  w.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return w;
}

nlohmann::ordered_json node_tables_json(const std::vector<NodeTableVerdict>& v, const SignatureTable& standard,
                                        const WiderTable& wider, const std::vector<signed char>& one_ring) {
  nlohmann::ordered_json j;
  j["bounds"] = {{"interior_valences", wider.bounds.interior_valences},
                 {"boundary_valences", wider.bounds.boundary_valences},
                 {"max_hexahedra", wider.bounds.max_hexahedra}};
  j["types"] = {{"interior", wider.table.types->interior().types.size()},
                {"boundary", wider.table.types->boundary().types.size()}};
  j["seconds"] = wider.seconds;
  constexpr NodeTableClass kClasses[] = {NodeTableClass::standard, NodeTableClass::wider_only, NodeTableClass::none,
                                         NodeTableClass::defect};
  int count[4] = {0, 0, 0, 0}, ring[4][2] = {};
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array(), by_miss = nlohmann::ordered_json::object();
  for (const NodeTableVerdict& x : v) {
    const int c = static_cast<int>(x.cls);
    ++count[c];
    nlohmann::ordered_json n = {{"vertex", x.vertex}, {"boundary", x.boundary}, {"class", node_table_class_name(x.cls)},
                                {"type", type_id(standard, x.boundary, x.type)},
                                {"wider_type", type_id(wider.table, x.boundary, x.wider_type)}};
    if (x.miss.miss != TypeMiss::typed) n["miss"] = miss_json(x.miss);
    if (x.wider_miss.miss != TypeMiss::typed) n["wider_miss"] = miss_json(x.wider_miss);
    const int tested = one_ring.empty() ? -1 : one_ring[x.vertex];
    if (tested >= 0) {
      n["one_ring"] = tested == 1;
      ++ring[c][tested];
    }
    if (x.cls == NodeTableClass::none) {
      // The untyped nodes by why the larger table misses them, against the one-ring test.
      auto& r = by_miss[type_miss_name(x.wider_miss.miss)];
      if (r.is_null()) r = {{"nodes", 0}, {"one_ring_passed", 0}, {"one_ring_failed", 0}};
      r["nodes"] = r["nodes"].get<int>() + 1;
      if (tested >= 0) {
        const char* k = tested == 1 ? "one_ring_passed" : "one_ring_failed";
        r[k] = r[k].get<int>() + 1;
      }
    }
    nodes.push_back(n);
  }
  j["counts"] = nlohmann::ordered_json::object();
  for (NodeTableClass c : kClasses) j["counts"][node_table_class_name(c)] = count[static_cast<int>(c)];
  if (!one_ring.empty()) {
    j["one_ring"] = nlohmann::ordered_json::object();
    for (NodeTableClass c : kClasses)
      j["one_ring"][node_table_class_name(c)] = {{"passed", ring[static_cast<int>(c)][1]},
                                                 {"failed", ring[static_cast<int>(c)][0]}};
  }
  j["none_by_miss"] = by_miss;
  j["nodes"] = nodes;
  return j;
}

}  // namespace

nlohmann::ordered_json node_tables_report(const TetMesh& m, const OctField& f, const FieldGraph& g,
                                          const SignatureTable& standard, const TableBoundOptions& o,
                                          const std::vector<signed char>& one_ring) {
  const WiderTable wider = wider_table(o);
  return node_tables_json(node_table_classes(m, f, g, standard, wider.table), standard, wider, one_ring);
}

void print_node_tables(const nlohmann::ordered_json& j) {
  const auto& b = j["bounds"];
  std::printf("  node tables (D %s, B %s, H %d: %d interior, %d boundary types, %.2f s):",
              b["interior_valences"].dump().c_str(), b["boundary_valences"].dump().c_str(), b["max_hexahedra"].get<int>(),
              j["types"]["interior"].get<int>(), j["types"]["boundary"].get<int>(), j["seconds"].get<double>());
  for (const auto& [k, v] : j["counts"].items()) std::printf(" %s %d", k.c_str(), v.get<int>());
  std::printf("\n");
  for (const auto& n : j["nodes"]) {
    const std::string cls = n["class"].get<std::string>();
    if (cls != "wider_only" && cls != "none") continue;
    const auto& why = cls == "wider_only" ? n["miss"] : n["wider_miss"];
    std::printf("    v%d (%s): %s%s%s; %s: %s\n", n["vertex"].get<int>(), n["boundary"].get<bool>() ? "boundary" : "interior",
                cls.c_str(), cls == "wider_only" ? ", " : "",
                cls == "wider_only" ? n["wider_type"].get<std::string>().c_str() : "",
                why["reason"].get<std::string>().c_str(), why["detail"].get<std::string>().c_str());
  }
  if (!j.contains("one_ring")) return;
  std::printf("    one-ring test by class:");
  for (const auto& [k, v] : j["one_ring"].items())
    std::printf(" %s %d passed %d failed;", k.c_str(), v["passed"].get<int>(), v["failed"].get<int>());
  std::printf("\n");
}

}  // namespace hexable::cli
