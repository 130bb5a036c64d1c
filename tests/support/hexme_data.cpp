#include "tests/support/hexme_data.h"

#include <filesystem>
#include <stdexcept>

namespace hexable::test {

std::string hexme_mesh(const std::string& name) {
  const std::string path = std::string(HEXABLE_DATA_DIR) + "/hexme/" + name;
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error("missing " + path + ": the checked-in HexMe meshes (data/hexme/README.md)");
  return path;
}

}  // namespace hexable::test
