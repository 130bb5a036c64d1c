#include "core/merge/io/graph_json.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/merge/inputs/mesh_split.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"

namespace hexable {

namespace {

using Json = nlohmann::json;

// "p/q" with q in {1, 2, 4} as quarters, or throws with `where`.
int parse_quarters(const Json& j, const std::string& where) {
  if (!j.is_string()) throw Error(where + ": \"index\" must be a string such as \"-1/4\"");
  const std::string s = j.get<std::string>();
  const std::size_t slash = s.find('/');
  try {
    std::size_t used = 0;
    const int num = std::stoi(s.substr(0, slash), &used);
    if (used != s.substr(0, slash).size()) throw std::invalid_argument(s);
    int den = 1;
    if (slash != std::string::npos) {
      den = std::stoi(s.substr(slash + 1), &used);
      if (used != s.size() - slash - 1) throw std::invalid_argument(s);
    }
    if (den != 1 && den != 2 && den != 4) throw std::invalid_argument(s);
    const int q = num * (4 / den);
    if (q == 0) throw Error(where + ": index 0 is a regular edge; list singular edges only");
    if (q < -4 || q > 2) throw Error(where + ": index " + s + " is outside -1 .. 1/2");
    return q;
  } catch (const std::logic_error&) {
    throw Error(where + ": index \"" + s + "\" is not a quarter-integer such as \"1/4\" or \"-1/2\"");
  }
}

int vertex_id(const Json& j, int num_vertices, const std::string& where) {
  if (!j.is_number_integer()) throw Error(where + ": a vertex id must be an integer");
  const long v = j.get<long>();
  if (v < 0 || v >= num_vertices)
    throw Error(where + ": v" + std::to_string(v) + " is out of range (the mesh has " + std::to_string(num_vertices) +
                " vertices)");
  return static_cast<int>(v);
}

void only_keys(const Json& j, const std::set<std::string>& keys, const std::string& where) {
  if (!j.is_object()) throw Error(where + ": must be an object");
  for (const auto& [k, _] : j.items())
    if (!keys.count(k)) throw Error(where + ": unknown field \"" + k + "\"");
  for (const std::string& k : keys)
    if (!j.contains(k)) throw Error(where + ": missing \"" + k + "\"");
}

const Json& array_field(const Json& doc, const std::string& key, const std::string& file) {
  if (!doc.contains(key) || !doc[key].is_array()) throw Error(file + ": \"" + key + "\" must be an array");
  return doc[key];
}

}  // namespace

GraphInput read_graph_json(const std::string& path, const VertexTypeTable& types) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return read_graph_json_text(ss.str(), path, types);
}

GraphInput read_graph_json_text(const std::string& text, const std::string& file, const VertexTypeTable& types) {
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const Json::exception& e) {
    throw Error(file + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object()) throw Error(file + ": the top level must be an object");
  if (doc.value("format", Json()) != "hexable-graph") throw Error(file + ": \"format\" must be \"hexable-graph\"");
  if (doc.value("version", Json()) != 1) throw Error(file + ": only \"version\": 1 is known");
  if (!doc.contains("mesh") || !doc["mesh"].is_string()) throw Error(file + ": \"mesh\" must be a file name");
  const std::string mesh_name = doc["mesh"].get<std::string>();
  GraphInput g;
  g.mesh_path = (std::filesystem::path(file).parent_path() / mesh_name).string();
  TetMeshFile tf = read_tet_mesh(g.mesh_path);
  g.warnings = tf.warnings;
  const TetMesh& m0 = tf.mesh;

  SplitInput split{m0, std::vector<int>(m0.num_edges(), 0)};
  const Json& edges = array_field(doc, "edges", file);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string where = file + ": edges[" + std::to_string(i) + "]";
    only_keys(edges[i], {"v", "index"}, where);
    const Json& ends = edges[i]["v"];
    if (!ends.is_array() || ends.size() != 2) throw Error(where + ": \"v\" must be two vertex ids");
    const int a = vertex_id(ends[0], m0.num_vertices(), where), b = vertex_id(ends[1], m0.num_vertices(), where);
    const int e = find_edge(m0, a, b);
    if (e < 0) throw Error(where + ": " + vert_name(a) + "-" + vert_name(b) + " is not an edge of " + mesh_name);
    if (split.index4[e] != 0) throw Error(where + ": " + vert_name(a) + "-" + vert_name(b) + " is listed twice");
    split.index4[e] = parse_quarters(edges[i]["index"], where);
  }
  std::vector<TypedNode> typed;
  std::vector<char> listed(m0.num_vertices(), 0);
  const Json& nodes = array_field(doc, "nodes", file);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string where = file + ": nodes[" + std::to_string(i) + "]";
    only_keys(nodes[i], {"v", "type"}, where);
    const int v = vertex_id(nodes[i]["v"], m0.num_vertices(), where);
    if (!nodes[i]["type"].is_string()) throw Error(where + ": \"type\" must be a table id such as \"I04\"");
    const std::string id = nodes[i]["type"].get<std::string>();
    const VertexTypeEntry* type = types.find(id);
    if (!type) throw Error(where + ": unknown vertex type \"" + id + "\" (data/vertex_types/ has I01..I" +
                           std::to_string(types.interior().types.size()) + " and B001..B" +
                           std::to_string(types.boundary().types.size()) + ")");
    if (listed[v]) throw Error(where + ": " + vert_name(v) + " is listed twice");
    listed[v] = 1;
    typed.push_back({v, type, where});
  }
  GraphInput built = graph_problem(m0, std::move(split.index4), typed, file);
  g.problem = std::move(built.problem);
  g.splits = built.splits;
  return g;
}

std::string write_graph_json(const MergeProblem& p, const std::vector<GraphNode>& nodes, const std::string& mesh_name) {
  const TetMesh& m = p.mesh;
  std::ostringstream o;
  o << "{\"format\": \"hexable-graph\", \"version\": 1, \"mesh\": " << Json(mesh_name).dump() << ",\n \"edges\": [";
  bool first = true;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (p.index4[e] == 0) continue;
    o << (first ? "\n" : ",\n") << "  {\"v\": [" << m.edges[e][0] << ", " << m.edges[e][1] << "], \"index\": \""
      << eighths_to_string(2 * p.index4[e]) << "\"}";
    first = false;
  }
  o << "],\n \"nodes\": [";
  for (std::size_t i = 0; i < nodes.size(); ++i)
    o << (i ? ",\n" : "\n") << "  {\"v\": " << nodes[i].vertex << ", \"type\": " << Json(nodes[i].type).dump() << "}";
  o << "]}\n";
  return o.str();
}

}  // namespace hexable
