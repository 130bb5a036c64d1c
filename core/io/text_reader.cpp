#include "core/io/text_reader.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <limits>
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

std::ifstream open_input(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path + ": cannot open file");
  return f;
}

TextReader TextReader::open(const std::string& path) {
  std::ifstream f = open_input(path);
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
  if (pending_) {
    token = std::move(*pending_);
    pending_.reset();
    return true;
  }
  skip_space();
  token.clear();
  while (peek_char() >= 0 && !std::isspace(peek_char()) && !(comment_ && peek_char() == comment_))
    token.push_back(static_cast<char>(get_char()));
  return !token.empty();
}

bool TextReader::peek(std::string& token) {
  if (!next(token)) return false;
  pending_ = token;
  return true;
}

bool TextReader::at_end() {
  if (pending_) return false;
  skip_space();
  return peek_char() < 0;
}

std::string TextReader::token(const char* what) {
  std::string t;
  if (!next(t)) fail(std::string("unexpected end of file, expected ") + what);
  return t;
}

bool TextReader::is_integer(const std::string& t) {
  if (t.empty()) return false;
  errno = 0;
  char* end = nullptr;
  std::strtoll(t.c_str(), &end, 10);
  return errno == 0 && end == t.c_str() + t.size();
}

long long TextReader::integer(const char* what) {
  const std::string t = token(what);
  if (!is_integer(t)) fail(std::string("expected ") + what + " (an integer), found '" + t + "'");
  return std::strtoll(t.c_str(), nullptr, 10);
}

int TextReader::int32(const char* what) {
  const long long v = integer(what);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    fail(std::string(what) + " " + std::to_string(v) + " does not fit in 32 bits");
  return static_cast<int>(v);
}

long long TextReader::count(const char* what) {
  const long long n = integer(what);
  if (n < 0 || n >= (1ll << 31)) fail(std::string(what) + " " + std::to_string(n) + " is out of range");
  return n;
}

double TextReader::real(const char* what) {
  const std::string t = token(what);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size())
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
