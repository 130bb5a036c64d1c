#include "core/io/gmsh_msh.h"

#include <istream>
#include <map>
#include <unordered_map>

#include "core/io/text_reader.h"
#include "core/util/error.h"

namespace hexable::io {

namespace {

// Node counts of gmsh's element types 1..19 (gmsh reference manual, "MSH file format"): first
// and second order lines, triangles, quadrangles, tetrahedra, hexahedra, prisms, pyramids, points.
constexpr int kNodes[] = {0, 2, 3, 4, 4, 8, 6, 5, 3, 6, 9, 10, 27, 18, 14, 1, 8, 20, 15, 13};

struct Reader {
  TextReader& ts;
  Msh& msh;
  std::unordered_map<long long, int> node_index;
  std::map<int, std::vector<int>> entity_physical[4];  // per dimension: entity tag -> physical tags

  void expect(const std::string& word) {
    const std::string t = ts.token(word.c_str());
    if (t != word) ts.fail("expected " + word + ", found '" + t + "'");
  }
  MshElements& block(int type) {
    for (auto& b : msh.types)
      if (b.type == type) return b;
    msh.types.push_back({type, msh_nodes_per_element(type), {}, {}, {}, {}});
    return msh.types.back();
  }
  void add_node(long long tag, const std::array<double, 3>& p) {
    if (!node_index.emplace(tag, static_cast<int>(msh.points.size())).second)
      ts.fail("node " + std::to_string(tag) + " is listed twice");
    msh.points.push_back(p);
  }
  int node(long long tag, long long element) {
    const auto it = node_index.find(tag);
    if (it == node_index.end())
      ts.fail("element " + std::to_string(element) + ": node " + std::to_string(tag) + " is not in $Nodes");
    return it->second;
  }
  // One element: its tags, then its node tags (the element type decides their number).
  void element(MshElements& b, long long tag, int line, int physical, int entity) {
    b.lines.push_back(line);
    b.physical.push_back(physical);
    b.entity.push_back(entity);
    for (int k = 0; k < b.nodes; ++k) b.ids.push_back(node(ts.integer("a node tag"), tag));
  }
  std::array<double, 3> point() {
    std::array<double, 3> p{};
    for (double& x : p) x = ts.real("a node coordinate");
    return p;
  }

  void entities() {
    long long n[4];
    for (auto& x : n) x = ts.count("an entity count");
    for (int dim = 0; dim < 4; ++dim)
      for (long long i = 0; i < n[dim]; ++i) {
        const int tag = ts.int32("an entity tag");
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) ts.real("a coordinate of the entity's box");
        std::vector<int>& phys = entity_physical[dim][tag];
        const long long np = ts.count("the number of physical tags");
        for (long long k = 0; k < np; ++k) phys.push_back(ts.int32("a physical tag"));
        if (dim == 0) continue;
        const long long nb = ts.count("the number of bounding entities");
        for (long long k = 0; k < nb; ++k) ts.int32("a bounding entity tag");
      }
    expect("$EndEntities");
  }
  void nodes41() {
    const long long blocks = ts.count("the number of node blocks");
    ts.count("the number of nodes");
    ts.integer("the smallest node tag");
    ts.integer("the largest node tag");
    for (long long b = 0; b < blocks; ++b) {
      const long long dim = ts.integer("the entity dimension");
      ts.int32("the entity tag");
      const long long parametric = ts.integer("the parametric flag");
      const long long n = ts.count("the number of nodes in the block");
      std::vector<long long> tags;
      for (long long i = 0; i < n; ++i) tags.push_back(ts.integer("a node tag"));
      for (long long i = 0; i < n; ++i) {
        const std::array<double, 3> p = point();
        for (long long k = 0; parametric && k < dim; ++k) ts.real("a parametric coordinate");
        add_node(tags[i], p);
      }
    }
    expect("$EndNodes");
  }
  void elements41() {
    const long long blocks = ts.count("the number of element blocks");
    ts.count("the number of elements");
    ts.integer("the smallest element tag");
    ts.integer("the largest element tag");
    for (long long b = 0; b < blocks; ++b) {
      const long long dim = ts.integer("the entity dimension");
      const int entity = ts.int32("the entity tag");
      const int type = ts.int32("the element type");
      const long long n = ts.count("the number of elements in the block");
      if (dim < 0 || dim > 3) ts.fail("entity dimension " + std::to_string(dim));
      if (msh_nodes_per_element(type) == 0) ts.fail("element type " + std::to_string(type) + " is not known to this reader");
      const auto it = entity_physical[dim].find(entity);
      const int physical = it != entity_physical[dim].end() && !it->second.empty() ? it->second.front() : 0;
      MshElements& blk = block(type);
      for (long long i = 0; i < n; ++i) {
        const long long tag = ts.integer("an element tag");
        element(blk, tag, ts.line(), physical, entity);
      }
    }
    expect("$EndElements");
  }
  void nodes22() {
    const long long n = ts.count("the number of nodes");
    for (long long i = 0; i < n; ++i) {
      const long long tag = ts.integer("a node tag");
      add_node(tag, point());
    }
    expect("$EndNodes");
  }
  void elements22() {
    const long long n = ts.count("the number of elements");
    for (long long i = 0; i < n; ++i) {
      const long long tag = ts.integer("an element tag");
      const int line = ts.line();
      const int type = ts.int32("the element type");
      if (msh_nodes_per_element(type) == 0) ts.fail("element type " + std::to_string(type) + " is not known to this reader");
      const long long ntags = ts.count("the number of element tags");
      int physical = 0, entity = 0;
      for (long long k = 0; k < ntags; ++k) {
        const int t = ts.int32("an element tag");
        if (k == 0) physical = t;
        if (k == 1) entity = t;
      }
      element(block(type), tag, line, physical, entity);
    }
    expect("$EndElements");
  }
  // A section this reader does not interpret ($PhysicalNames, $Periodic, $NodeData, ...).
  void skip(const std::string& name) {
    const std::string end = "$End" + name.substr(1);
    std::string t;
    while (ts.next(t))
      if (t == end) return;
    ts.fail("no " + end + " before the end of the file");
  }
};

}  // namespace

int msh_nodes_per_element(int type) {
  return type >= 1 && type < static_cast<int>(std::size(kNodes)) ? kNodes[type] : 0;
}

const MshElements* Msh::find(int type) const {
  for (const auto& b : types)
    if (b.type == type) return &b;
  return nullptr;
}

Msh read_msh(const std::string& path) {
  std::ifstream f = open_input(path);
  return read_msh(f, path);
}

Msh read_msh(std::istream& in, const std::string& file_name) {
  TextReader ts(in, file_name);
  Msh msh;
  Reader r{ts, msh, {}, {}};
  std::string key;
  if (!ts.next(key) || key != "$MeshFormat") ts.fail("not a gmsh file (expected $MeshFormat, found '" + key + "')");
  msh.version = ts.token("the format version");
  if (msh.version != "4.1" && msh.version != "2.2")
    ts.fail("gmsh format version " + msh.version + " (this reader knows 4.1 and 2.2)");
  if (ts.integer("the file type") != 0)
    ts.fail("a binary .msh file (only ASCII is read: gmsh -format msh41 or msh22 without -bin)");
  ts.integer("the data size");
  r.expect("$EndMeshFormat");
  bool nodes = false, elements = false;
  const bool v4 = msh.version == "4.1";
  while (ts.next(key)) {
    if (key == "$Entities" && v4) {
      r.entities();
    } else if (key == "$Nodes") {
      if (nodes) ts.fail("a second $Nodes section");
      v4 ? r.nodes41() : r.nodes22();
      nodes = true;
    } else if (key == "$Elements") {
      if (!nodes) ts.fail("$Elements before $Nodes");
      if (elements) ts.fail("a second $Elements section");
      v4 ? r.elements41() : r.elements22();
      elements = true;
    } else if (key.size() > 1 && key[0] == '$') {
      r.skip(key);
    } else {
      ts.fail("expected a section ($Nodes, $Elements, ...), found '" + key + "'");
    }
  }
  if (!nodes) ts.fail("no $Nodes section");
  if (!elements) ts.fail("no $Elements section");
  return msh;
}

}  // namespace hexable::io
