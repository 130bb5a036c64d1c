// The message of the hexable::Error that `f` throws, or "" if it throws none: tests compare
// error messages (file:line and element names) exactly.
#pragma once
#include <string>

#include "core/util/error.h"

namespace hexable::testing {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const hexable::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace hexable::testing
