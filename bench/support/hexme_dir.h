// Where the benchmarks on the full HexMe set find its meshes: the environment variable
// HEXABLE_HEXME_DIR when set, else the CMake option of the same name (empty by default). The
// checked-in data/hexme/ holds only the small meshes the tests need (data/hexme/README.md).
#pragma once
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace hexable::bench {

// The path of HexMe mesh `file` (e.g. "s09u_bridge.vtk"), or "" after marking the benchmark
// skipped with a message that names the folder looked in and how to give another.
inline std::string hexme_mesh(benchmark::State& state, const std::string& file) {
  const char* env = std::getenv("HEXABLE_HEXME_DIR");
  const std::string dir = env && *env ? env : HEXABLE_HEXME_DIR;
  const std::string path = dir + "/" + file;
  if (dir.empty() || !std::filesystem::is_regular_file(path)) {
    state.SkipWithError(("no HexMe mesh " + file + " in '" + dir +
                         "': set HEXABLE_HEXME_DIR (environment or CMake option) to a folder of HexMe meshes")
                            .c_str());
    return "";
  }
  return path;
}

}  // namespace hexable::bench
