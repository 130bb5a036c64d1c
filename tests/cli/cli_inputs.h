// The small checked-in inputs the CLI tests run commands on, and files in the test's scratch
// folder (tests/support/cli_run.h).
#pragma once
#include <string>

#include "tests/support/cli_run.h"

namespace hexable::test {

inline const std::string kData = HEXABLE_DATA_DIR;
inline const std::string kHex = kData + "/meshes/valence3_edge.vtk";         // 3 hexahedra
inline const std::string kTets = kData + "/meshes/valence5_edge_tets.vtk";   // 120 tetrahedra
inline const std::string kField = kData + "/fields/s02c_prism_repaired.vtk"; // a repaired HexMe field

// A file in the folder `work` of the running test's scratch folder.
inline std::string work(const std::string& name) { return (scratch_dir("work") / name).string(); }

}  // namespace hexable::test
