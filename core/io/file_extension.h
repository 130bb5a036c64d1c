// The lower-case extension of a file name (".vtk", ".mesh", ".ovm"), by which the readers pick
// a format; "" when the last path component has none.
#pragma once
#include <cctype>
#include <string>

namespace hexable::io {

inline std::string file_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace hexable::io
