// Files of ../shared (the HexMe meshes beside the checkout) for the tests that read them. A test
// that needs one fails, naming the missing path, instead of passing without its subject.
#pragma once
#include <string>

namespace hexable::test {

// HEXABLE_SHARED_DIR + "/" + relative; throws std::runtime_error (reported by gtest as the
// test's failure) saying what is missing and where the tests expect it.
std::string shared_file(const std::string& relative);

}  // namespace hexable::test
