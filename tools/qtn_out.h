// `--qtn-out FILE` of smooth, repair and merge: the frames of the field the command writes, one
// quaternion per tetrahedron in the order of its field file (`.qtn`, docs/formats.md), for tools
// that read per-tet frames (AlgoHex-style); `hexable field MESH --qtn FILE` reads it back.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace hexable::cli {

inline CLI::Option* add_qtn_out_option(CLI::App& sub, std::string& path) {
  return sub.add_option("--qtn-out", path,
                        "Write the field's frames as .qtn (w x y z per tetrahedron, in the order of the field file)");
}

}  // namespace hexable::cli
