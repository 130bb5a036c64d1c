// Fuzz target: VertexTypeTable::classify on arbitrary bytes read as a vertex link (first byte:
// vertex count, then triples of vertex ids). classify must accept anything, and the valence
// histogram shortcut must agree with the canonical code (thesis 2.1.3 tables, built in memory).
#include <cstdint>

#include "core/topology/vertex_type_table.h"
#include "enumerate/vertex_types.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hexable::VertexTypeTable table = hexable::VertexTypeTable::from_lists(
      hexable::enumerate::interior_types({}), hexable::enumerate::boundary_types({}), "enumeration");
  if (size < 1) return 0;
  hexable::VertexLink link{data[0] % 40, {}};
  for (std::size_t i = 1; i + 2 < size; i += 3)
    link.triangles.push_back({data[i] % 40 - 2, data[i + 1] % 40 - 2, data[i + 2] % 40 - 2});
  if (table.classify_entry(link) != table.classify_by_code(link)) __builtin_trap();
  return 0;
}
