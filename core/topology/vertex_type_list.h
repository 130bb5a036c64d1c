// One table of hex-mesh vertex types (thesis 2.1.3): the interior types (sphere links) or the
// boundary types (disc links) under one convention, as checked in at data/vertex_types/ and
// written by `hexable enumerate`. The JSON format is specified in docs/vertex_types.md.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/topology/link_code.h"
#include "core/topology/vertex_link.h"

namespace hexable {

enum class VertexKind { interior, boundary };

const char* vertex_kind_name(VertexKind k);  // "interior" / "boundary"

// The bounds a table was enumerated under.
struct VertexTypeConvention {
  std::vector<int> interior_valences;  // D: triangles at an interior link vertex, ascending
  std::vector<int> boundary_valences;  // B: triangles at a disc boundary vertex ([] interior)
  // H: at most this many triangles (hexahedra). Interior tables leave it unset when D <= 5,
  // where Euler's formula alone bounds them (3i + 2j + k = 12, thesis eq. 2.2).
  std::optional<int> max_hexahedra;
  MirrorImages mirror_images = MirrorImages::distinct;
  bool operator==(const VertexTypeConvention&) const = default;
};

struct VertexTypeEntry {
  std::string id;                               // "I01", "B004"
  int num_hexahedra = 0;                        // T, the number of triangles
  std::vector<std::array<int, 3>> triangles;    // consistently oriented
  std::vector<int> boundary;                    // disc boundary cycle in orientation order
  std::vector<int> valence;                     // triangles at each link vertex
  std::vector<int> signature;                   // interior: vertices per valence of D
  std::string mirror_of;                        // id of the mirror image (itself if achiral)
  // The vertex's term in eq. 2.3 in eighths: 1 - T/8 interior, (1 - T/4)/2 boundary.
  int hopf_poincare_eighths = 0;

  VertexLink link() const;
  bool achiral() const { return mirror_of == id; }
};

struct VertexTypeList {
  VertexKind kind = VertexKind::interior;
  VertexTypeConvention convention;
  std::vector<VertexTypeEntry> types;
};

// eq. 2.3 term of a vertex with T hexahedra, in eighths.
int hopf_poincare_eighths(VertexKind kind, int num_hexahedra);
// n/8 as a reduced fraction: "3/8", "-1/2", "0", "1".
std::string eighths_to_string(int eighths);

// Parses a table; hexable::Error naming `file` (and the entry id) on any problem of shape.
VertexTypeList parse_vertex_type_list(const std::string& text, const std::string& file);
// The table as JSON text, one type per line; deterministic (ids and order as in `list`).
std::string vertex_type_list_json(const VertexTypeList& list);

}  // namespace hexable
