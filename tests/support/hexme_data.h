// The HexMe tet meshes checked in under data/hexme/ (data/hexme/README.md: which, from where,
// under which license) for the tests that read them. A test whose mesh is missing fails naming
// the path instead of passing without its subject.
#pragma once
#include <string>

namespace hexable::test {

// HEXABLE_DATA_DIR "/hexme/" + name (e.g. "s01c_cube.vtk"); throws std::runtime_error (reported
// by gtest as the test's failure) when the file is not there.
std::string hexme_mesh(const std::string& name);

}  // namespace hexable::test
