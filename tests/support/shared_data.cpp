#include "tests/support/shared_data.h"

#include <filesystem>
#include <stdexcept>

namespace hexable::test {

std::string shared_file(const std::string& relative) {
  const std::string path = std::string(HEXABLE_SHARED_DIR) + "/" + relative;
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error("missing " + path + ": this test needs the shared data (HexMe meshes) in " +
                             HEXABLE_SHARED_DIR + ", beside the checkout");
  return path;
}

}  // namespace hexable::test
