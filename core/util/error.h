// The one exception type of hexable: a message a user can act on, naming the file, line or
// element at fault. Library code throws it for bad input; the CLI prints it and exits 1.
#pragma once
#include <stdexcept>
#include <string>

namespace hexable {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace hexable
