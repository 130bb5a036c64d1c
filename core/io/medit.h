// MEDIT .mesh (ASCII) at the format level: vertices and every element section with its
// references, ids converted from 1-based to 0-based and range-checked. Sections of unknown
// layout are skipped. The accepted layout is documented in docs/formats.md.
#pragma once
#include <array>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace hexable::io {

// One element section (`Tetrahedra`, `Hexahedra`, `Triangles`, ...): element i has vertex ids
// ids[i * nodes .. (i+1) * nodes) (0-based), reference refs[i], read on input line lines[i].
struct MeditElements {
  std::string keyword;
  int nodes = 0;
  std::vector<int> ids, refs, lines;
  int size() const { return static_cast<int>(refs.size()); }
  std::span<const int> element(int i) const {
    return {ids.data() + static_cast<std::size_t>(i) * nodes, static_cast<std::size_t>(nodes)};
  }
};

struct Medit {
  int dimension = 3;
  std::vector<std::array<double, 3>> vertices;  // z = 0 for dimension 2
  std::vector<int> vertex_refs;
  std::vector<MeditElements> sections;           // in file order
  const MeditElements* find(const std::string& keyword) const;  // nullptr if absent
};

// The element keywords this reader knows, with their node counts (0 if not an element section).
int medit_nodes_per_element(const std::string& keyword);

Medit read_medit(const std::string& path);
Medit read_medit(std::istream& in, const std::string& file_name);
void write_medit(std::ostream& out, const Medit& mesh);
std::string write_medit(const Medit& mesh);

}  // namespace hexable::io
