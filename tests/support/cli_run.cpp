#include "tests/support/cli_run.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hexable::test {
namespace {

std::filesystem::path test_root(const testing::TestInfo* info) {
  std::string name = "hexable_";
  if (info) name += std::string(info->test_suite_name()) + "_" + info->name();
  name += "_" + std::to_string(getpid());
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  return std::filesystem::temp_directory_path() / name;
}

// Removes each test's scratch folders when the test ends, so /tmp does not fill up.
struct ScratchCleaner : testing::EmptyTestEventListener {
  void OnTestEnd(const testing::TestInfo& info) override {
    std::error_code ec;
    std::filesystem::remove_all(test_root(&info), ec);
  }
};
const bool kCleanerInstalled = [] {
  testing::UnitTest::GetInstance()->listeners().Append(new ScratchCleaner);
  return true;
}();

}  // namespace

std::filesystem::path scratch_dir(const std::string& tag) {
  auto dir = test_root(testing::UnitTest::GetInstance()->current_test_info());
  if (!tag.empty()) dir /= tag;
  std::filesystem::create_directories(dir);
  return dir;
}

nlohmann::json run_hexable_json(const std::string& args) {
  const CliRun r = run_hexable(args + " --json");
  EXPECT_EQ(r.status, 0) << args << "\n" << r.text();
  const std::filesystem::path out = scratch_dir() / "report.json";
  std::ofstream(out) << r.out;
  std::ifstream in(out);
  return nlohmann::json::parse(in);
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun run_hexable(const std::string& args) {
  const auto dir = scratch_dir("run");
  const auto out = dir / "stdout", err = dir / "stderr";
  const std::string cmd = std::string(HEXABLE_BINARY) + " " + args + " >" + out.string() + " 2>" +
                          err.string() + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = raw == -1 ? -1 : WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace hexable::test
