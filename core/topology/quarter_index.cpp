#include "core/topology/quarter_index.h"

namespace hexable {

std::string quarter_string(int index4) {
  if (index4 == 0) return "0";
  int num = index4, den = 4;
  while (num % 2 == 0 && den > 1) num /= 2, den /= 2;
  return den == 1 ? std::to_string(num) : std::to_string(num) + "/" + std::to_string(den);
}

}  // namespace hexable
