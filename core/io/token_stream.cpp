#include "core/io/token_stream.h"

#include <cerrno>
#include <cstdlib>

namespace hexable::io {

bool TokenStream::next(std::string& token) {
  if (pending_) {
    token = std::move(*pending_);
    pending_.reset();
    return true;
  }
  return r_.next(token);
}

std::string TokenStream::token(const char* what) {
  std::string t;
  if (!next(t)) fail(std::string("unexpected end of file, expected ") + what);
  return t;
}

bool TokenStream::peek(std::string& token) {
  if (!next(token)) return false;
  pending_ = token;
  return true;
}

bool TokenStream::is_integer(const std::string& t) {
  if (t.empty()) return false;
  errno = 0;
  char* end = nullptr;
  std::strtoll(t.c_str(), &end, 10);
  return errno == 0 && end == t.c_str() + t.size();
}

long long TokenStream::integer(const char* what) {
  const std::string t = token(what);
  if (!is_integer(t)) fail(std::string("expected ") + what + " (an integer), found '" + t + "'");
  return std::strtoll(t.c_str(), nullptr, 10);
}

long long TokenStream::count(const char* what) {
  const long long n = integer(what);
  if (n < 0 || n >= (1ll << 31)) fail(std::string(what) + " " + std::to_string(n) + " is out of range");
  return n;
}

double TokenStream::real(const char* what) {
  const std::string t = token(what);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size())
    fail(std::string("expected ") + what + " (a number), found '" + t + "'");
  return v;
}

}  // namespace hexable::io
