// Fuzz target: the MEDIT reader on arbitrary bytes. Either it throws hexable::Error, or writing
// what it read and reading that back gives every vertex (coordinates, references) and every
// element of every section (keyword, vertex ids, reference) unchanged, and the same text again.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/io/medit.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"

namespace {

bool same_mesh(const hexable::io::Medit& a, const hexable::io::Medit& b) {
  if (a.dimension != b.dimension || a.vertex_refs != b.vertex_refs || !hexable::fuzz::same_reals(a.vertices, b.vertices) ||
      a.sections.size() != b.sections.size())
    return false;
  for (std::size_t s = 0; s < a.sections.size(); ++s) {
    const auto &x = a.sections[s], &y = b.sections[s];
    if (x.keyword != y.keyword || x.nodes != y.nodes || x.ids != y.ids || x.refs != y.refs) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexable;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const io::Medit parsed = io::read_medit(in, "fuzz");
    const std::string text = io::write_medit(parsed);
    std::istringstream again(text);
    const io::Medit back = io::read_medit(again, "fuzz-rewritten");
    fuzz::require(same_mesh(parsed, back), "MEDIT read back differs from what was written");
    fuzz::require(io::write_medit(back) == text, "MEDIT written twice differs");
  } catch (const Error&) {
  }
  return 0;
}
