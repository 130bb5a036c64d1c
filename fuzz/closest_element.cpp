// Fuzz target: closest() on arbitrary bytes read as a quaternion (first byte even) or a 3x3
// matrix (odd). Either an element is returned or hexable::Error is thrown; nothing else.
#include <cstdint>
#include <cstring>

#include "core/group/octahedral.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool matrix = data[0] & 1;
  double v[9] = {};
  std::memcpy(v, data + 1, std::min(size - 1, sizeof v));
  try {
    hexable::Oct g;
    if (matrix) {
      hexable::Mat3d m;
      for (int i = 0; i < 9; ++i) m[i / 3][i % 3] = v[i];
      g = hexable::closest(m);
    } else {
      g = hexable::closest(hexable::Quat{v[0], v[1], v[2], v[3]});
    }
    if (g.id() < 0 || g.id() >= hexable::Oct::order) __builtin_trap();
  } catch (const hexable::Error&) {
  }
  return 0;
}
