#include "core/io/text_reader.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/util/error.h"

namespace hexable::io {

TextReader::TextReader(std::istream& in, std::string file_name) : file_(std::move(file_name)) {
  // Read everything once: the formats are small enough and it makes peeking trivial.
  std::ostringstream ss;
  ss << in.rdbuf();
  buffer_ = ss.str();
}

TextReader TextReader::open(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path + ": cannot open file");
  return TextReader(f, path);
}

int TextReader::peek_char() { return pos_ < buffer_.size() ? static_cast<unsigned char>(buffer_[pos_]) : -1; }

int TextReader::get_char() {
  if (pos_ >= buffer_.size()) return -1;
  const char c = buffer_[pos_++];
  if (c == '\n') ++line_;
  return static_cast<unsigned char>(c);
}

void TextReader::skip_space() {
  for (;;) {
    const int c = peek_char();
    if (c < 0) return;
    if (comment_ && c == comment_) {
      while (peek_char() >= 0 && peek_char() != '\n') get_char();
    } else if (std::isspace(c)) {
      get_char();
    } else {
      return;
    }
  }
}

bool TextReader::next(std::string& token) {
  skip_space();
  token.clear();
  while (peek_char() >= 0 && !std::isspace(peek_char()) && !(comment_ && peek_char() == comment_))
    token.push_back(static_cast<char>(get_char()));
  return !token.empty();
}

bool TextReader::at_end() {
  skip_space();
  return peek_char() < 0;
}

std::string TextReader::token(const char* what) {
  std::string t;
  if (!next(t)) fail(std::string("unexpected end of file, expected ") + what);
  return t;
}

long long TextReader::integer(const char* what) {
  const std::string t = token(what);
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (errno != 0 || end != t.c_str() + t.size())
    fail(std::string("expected ") + what + " (an integer), found '" + t + "'");
  return v;
}

double TextReader::real(const char* what) {
  const std::string t = token(what);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size())
    fail(std::string("expected ") + what + " (a number), found '" + t + "'");
  return v;
}

std::string TextReader::rest_of_line() {
  std::string s;
  while (peek_char() >= 0 && peek_char() != '\n') s.push_back(static_cast<char>(get_char()));
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

void TextReader::fail(const std::string& message) const {
  throw Error(file_ + ":" + std::to_string(line_) + ": " + message);
}

}  // namespace hexable::io
