// Fuzz target: the OpenVolumeMesh ASCII reader on arbitrary bytes. Either it throws
// hexable::Error, or writing what it read and reading that back gives every vertex, edge, face,
// polyhedron and property (entity, type, name, tokens) unchanged, and the same text again.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/io/ovm.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"

namespace {

bool same_records(const hexable::io::OvmRecords& a, const hexable::io::OvmRecords& b) {
  return a.offsets == b.offsets && a.items == b.items;
}

bool same_mesh(const hexable::io::Ovm& a, const hexable::io::Ovm& b) {
  if (!hexable::fuzz::same_reals(a.vertices, b.vertices) || a.edges != b.edges || !same_records(a.faces, b.faces) ||
      !same_records(a.polyhedra, b.polyhedra) || a.properties.size() != b.properties.size())
    return false;
  for (std::size_t i = 0; i < a.properties.size(); ++i) {
    const auto &x = a.properties[i], &y = b.properties[i];
    if (x.entity != y.entity || x.type != y.type || x.name != y.name || x.tokens != y.tokens) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexable;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const io::Ovm parsed = io::read_ovm(in, "fuzz");
    const std::string text = io::write_ovm(parsed);
    std::istringstream again(text);
    const io::Ovm back = io::read_ovm(again, "fuzz-rewritten");
    fuzz::require(same_mesh(parsed, back), "OVM read back differs from what was written");
    fuzz::require(io::write_ovm(back) == text, "OVM written twice differs");
  } catch (const Error&) {
  }
  return 0;
}
