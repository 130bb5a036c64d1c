// Whitespace-token reader for the ASCII mesh formats (MEDIT, legacy VTK, OVM) that tracks the
// file name and line number, so every parse error says where it happened ("f.mesh:12: ...").
// One token of look-ahead serves the grammars with optional parts (`SCALARS ... [ncomp]`).
#pragma once
#include <cstdint>
#include <fstream>
#include <istream>
#include <optional>
#include <string>

namespace hexable::io {

// The file for reading, or hexable::Error "path: cannot open file".
std::ifstream open_input(const std::string& path);

class TextReader {
 public:
  TextReader(std::istream& in, std::string file_name);
  static TextReader open(const std::string& path);  // throws hexable::Error if unreadable

  // Next whitespace-separated token; `comment` (e.g. '#') starts a comment to end of line.
  // Returns false at end of file.
  bool next(std::string& token);
  bool peek(std::string& token);               // the next token without consuming it
  void unget(std::string token) { pending_ = std::move(token); }
  std::string token(const char* what);  // next token or error "expected <what>"
  long long integer(const char* what);  // next token as a whole number or error
  int int32(const char* what);          // next token as a whole number within int's range or error
  long long count(const char* what);    // a non-negative integer below 2^31 or error
  double real(const char* what);        // next token as a finite-or-not double or error
  static bool is_integer(const std::string& t);
  std::string rest_of_line();           // the remainder of the current line, trimmed
  bool at_end();

  void set_comment_char(char c) { comment_ = c; }
  int line() const { return line_; }
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& message) const;  // throws "file:line: message"

 private:
  int peek_char();
  int get_char();
  void skip_space();

  std::string file_;
  int line_ = 1;
  char comment_ = 0;
  std::string buffer_;
  std::size_t pos_ = 0;
  std::optional<std::string> pending_;
};

}  // namespace hexable::io
