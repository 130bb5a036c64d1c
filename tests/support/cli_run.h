// Running the `hexable` executable from tests, and scratch folders that parallel ctest
// processes never share.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace hexable::test {

struct CliRun {
  int status = 0;   // the exit code (non-zero also when the process died)
  std::string out;  // standard output
  std::string err;  // standard error
  std::string text() const { return out + err; }
};

// Runs `hexable ARGS` through the shell (ARGS may hold redirections), capturing both streams.
CliRun run_hexable(const std::string& args);

// A folder for the running test (created if missing): its name holds the test's name and the
// process id, so concurrently running tests (ctest -j) never share files.
std::filesystem::path scratch_dir(const std::string& tag = "");

std::string slurp(const std::filesystem::path& path);

// Runs `hexable ARGS --json`, expects exit 0, writes its standard output to `report.json` in
// the scratch folder and returns the report read back from that file.
nlohmann::json run_hexable_json(const std::string& args);

}  // namespace hexable::test
