// OpenVolumeMesh ASCII (.ovm) at the format level: vertices, edges (vertex pairs), faces as
// half-edge lists, polyhedra as half-face lists, and the property blocks that follow kept as raw
// named token lists for later interpretation. Half-edge 2e runs along edge e from its first to its
// second vertex, 2e+1 the other way; half-face 2f is face f as listed, 2f+1 reversed.
// The accepted layout is documented in docs/formats.md.
#pragma once
#include <array>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace hexable::io {

// `EProp int "edge_valance"` followed by its values, as tokens. entity is the keyword
// (VProp, EProp, HEProp, FProp, HFProp, CProp, MProp).
struct OvmProperty {
  std::string entity, type, name;
  std::vector<std::string> tokens;
  int line = 0;                  // line of the header
  std::vector<int> token_lines;  // the line of each token (empty for properties made in memory)
};

// A list of variable-length records (faces or polyhedra).
struct OvmRecords {
  std::vector<int> offsets{0}, items, lines;
  int size() const { return static_cast<int>(offsets.size()) - 1; }
  std::span<const int> operator[](int i) const {
    return {items.data() + offsets[i], static_cast<std::size_t>(offsets[i + 1] - offsets[i])};
  }
  void add(std::span<const int> record, int line);
};

struct Ovm {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 2>> edges;
  OvmRecords faces;      // half-edge ids
  OvmRecords polyhedra;  // half-face ids
  std::vector<OvmProperty> properties;

  // The vertex a half-edge starts from, and the vertex cycle of a half-face.
  int halfedge_from(int he) const { return edges[he / 2][he % 2]; }
  int halfedge_to(int he) const { return edges[he / 2][1 - he % 2]; }
  std::vector<int> halfface_vertices(int hf) const;
  const OvmProperty* find_property(const std::string& entity, const std::string& name) const;
};

// Checks every id against its range and that each face's half-edges form a closed cycle.
Ovm read_ovm(const std::string& path);
Ovm read_ovm(std::istream& in, const std::string& file_name);
void write_ovm(std::ostream& out, const Ovm& mesh);
std::string write_ovm(const Ovm& mesh);

}  // namespace hexable::io
