// Fuzz target: the legacy VTK reader on arbitrary bytes. Either it parses, and then writing and
// re-reading gives the same text, or it throws hexable::Error; nothing else.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/io/vtk_legacy.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto parsed = hexable::io::read_vtk_legacy(in, "fuzz");
    const std::string text = hexable::io::write_vtk_legacy(parsed);
    std::istringstream again(text);
    if (hexable::io::write_vtk_legacy(hexable::io::read_vtk_legacy(again, "fuzz-rewritten")) != text) __builtin_trap();
  } catch (const hexable::Error&) {
  }
  return 0;
}
