// A TextReader with one token of look-ahead and number conversions that name the line, for the
// format readers whose grammar has optional parts (legacy VTK `SCALARS ... [ncomp]`, MEDIT
// sections of unknown layout).
#pragma once
#include <optional>
#include <string>

#include "core/io/text_reader.h"

namespace hexable::io {

class TokenStream {
 public:
  explicit TokenStream(TextReader& reader) : r_(reader) {}

  bool next(std::string& token);           // false at end of file
  std::string token(const char* what);      // next token or "unexpected end of file"
  bool peek(std::string& token);            // the next token without consuming it
  void unget(std::string token) { pending_ = std::move(token); }

  long long integer(const char* what);
  long long count(const char* what);        // a non-negative integer below 2^31
  double real(const char* what);
  static bool is_integer(const std::string& t);

  int line() const { return r_.line(); }  // the line of the last token read
  [[noreturn]] void fail(const std::string& message) const { r_.fail(message); }
  TextReader& reader() { return r_; }

 private:
  TextReader& r_;
  std::optional<std::string> pending_;
};

}  // namespace hexable::io
