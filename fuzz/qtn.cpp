// Fuzz target: the .qtn reader; byte 0 is the expected quaternion count (0..15). Either an
// error, or exactly that many finite quaternions that write and read back unchanged.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/field/field_io.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int expected = data[0] % 16;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    const auto q = hexable::read_qtn(in, "fuzz.qtn", expected);
    if (static_cast<int>(q.size()) != expected) __builtin_trap();
    for (const auto& x : q)
      for (double v : x)
        if (!std::isfinite(v)) __builtin_trap();
    std::istringstream again(hexable::write_qtn(q));
    if (hexable::read_qtn(again, "again.qtn", expected) != q) __builtin_trap();
  } catch (const hexable::Error&) {
  }
  return 0;
}
