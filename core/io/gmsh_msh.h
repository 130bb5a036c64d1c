// gmsh's `.msh` (ASCII, versions 4.1 and 2.2 as gmsh 4.8 writes them) at the format level: the
// nodes and every element with its gmsh type, physical tag and elementary (entity) tag. Node
// tags are gmsh's (any positive integers) and are mapped to 0-based indices in file order.
// The accepted layout is documented in docs/formats.md, "gmsh .msh".
#pragma once
#include <array>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace hexable::io {

// The elements of one gmsh element type (4 tetrahedron, 2 triangle, 1 line, 15 point, ...):
// element i has node indices ids[i * nodes .. (i+1) * nodes), physical tag physical[i] (0 when
// its entity has none), elementary tag entity[i], read on input line lines[i].
struct MshElements {
  int type = 0;
  int nodes = 0;
  std::vector<int> ids, physical, entity, lines;
  int size() const { return static_cast<int>(lines.size()); }
  std::span<const int> element(int i) const {
    return {ids.data() + static_cast<std::size_t>(i) * nodes, static_cast<std::size_t>(nodes)};
  }
};

struct Msh {
  std::string version;                        // "4.1" or "2.2"
  std::vector<std::array<double, 3>> points;  // in file order
  std::vector<MshElements> types;             // one per element type, in order of appearance
  const MshElements* find(int type) const;    // nullptr if absent
};

// The number of nodes of a gmsh element type, 0 for a type this reader does not know.
int msh_nodes_per_element(int type);

Msh read_msh(const std::string& path);
Msh read_msh(std::istream& in, const std::string& file_name);

}  // namespace hexable::io
