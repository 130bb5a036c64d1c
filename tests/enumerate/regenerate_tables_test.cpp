// `hexable enumerate --out DIR` reproduces the checked-in tables byte for byte, and refuses
// nonsensical bounds with a clear message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the hexable binary; returns its exit status and stores stderr in `err`.
int run(const std::string& args, std::string& err) {
  const auto log = std::filesystem::temp_directory_path() / "hexable_enumerate_test.err";
  const std::string cmd = std::string(HEXABLE_BINARY) + " " + args + " >/dev/null 2>" + log.string();
  const int status = std::system(cmd.c_str());
  err = slurp(log);
  std::filesystem::remove(log);
  return status;
}
}  // namespace

TEST(EnumerateCommand, Regenerates_the_checked_in_tables_byte_identically) {
  const auto dir = std::filesystem::temp_directory_path() / "hexable_enumerate_regen";
  std::filesystem::remove_all(dir);
  std::string err;
  ASSERT_EQ(run("enumerate --out " + dir.string(), err), 0) << err;
  for (const char* name : {"interior.json", "boundary.json"}) {
    const std::string fresh = slurp(dir / name);
    const std::string checked_in = slurp(std::filesystem::path(HEXABLE_DATA_DIR) / "vertex_types" / name);
    EXPECT_FALSE(fresh.empty()) << name;
    EXPECT_TRUE(fresh == checked_in) << name << " differs from data/vertex_types/" << name;
  }
  std::filesystem::remove_all(dir);
}

TEST(EnumerateCommand, Bad_bounds_give_clear_errors) {
  const auto dir = std::filesystem::temp_directory_path() / "hexable_enumerate_bad";
  const std::string out = " --out " + dir.string();
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--interior-valences 0,3", "interior valence 0: a valence must be positive"},
      {"--boundary-valences 0", "boundary valence 0: a valence must be positive"},
      {"--interior-valences 2,3", "interior valence 2"},
      {"--max-hexahedra 0", "max hexahedra 0"},
      {"--max-hexahedra 99", "above the supported"},
      {"--interior-valences 3,40", "above the supported"},
      {"--interior-valences ''", "interior valences: the set is empty"},
      {"--boundary-valences 3,a", "boundary valences: 'a' is not an integer"},
  };
  for (const auto& c : cases) {
    std::string err;
    EXPECT_NE(run("enumerate" + out + " " + c.args, err), 0) << c.args;
    EXPECT_NE(err.find(c.message), std::string::npos) << c.args << ": " << err;
  }
  std::filesystem::remove_all(dir);
}
