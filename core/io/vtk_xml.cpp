#include "core/io/vtk_xml.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/io/text_reader.h"
#include "core/util/error.h"

namespace hexable::io {

namespace {

struct Tag {
  std::string name;  // "/Name" for a closing tag
  std::map<std::string, std::string> attributes;
  bool self_closing = false;
  int line = 0;
  std::size_t end = 0;  // position after '>'
};

class XmlScanner {
 public:
  XmlScanner(const std::string& text, std::string file) : s_(text), file_(std::move(file)) {}
  [[noreturn]] void fail(int line, const std::string& m) const {
    throw Error(file_ + ":" + std::to_string(line) + ": " + m);
  }
  int line_at(std::size_t pos) {
    line_ += static_cast<int>(std::count(s_.begin() + static_cast<long>(counted_), s_.begin() + static_cast<long>(pos), '\n'));
    counted_ = pos;
    return line_;
  }
  // The next tag from pos, skipping the XML declaration and comments; false at the end.
  bool next(std::size_t& pos, Tag& tag) {
    for (;;) {
      pos = s_.find('<', pos);
      if (pos == std::string::npos) return false;
      if (s_.compare(pos, 4, "<!--") == 0) {
        pos = s_.find("-->", pos);
        if (pos == std::string::npos) fail(line_at(s_.size()), "unterminated comment");
        continue;
      }
      if (s_.compare(pos, 2, "<?") == 0) {
        pos = s_.find("?>", pos);
        if (pos == std::string::npos) fail(line_at(s_.size()), "unterminated declaration");
        continue;
      }
      break;
    }
    tag = Tag{};
    tag.line = line_at(pos);
    const std::size_t close = s_.find('>', pos);
    if (close == std::string::npos) fail(tag.line, "unterminated tag");
    std::string body = s_.substr(pos + 1, close - pos - 1);
    tag.end = close + 1;
    if (!body.empty() && body.back() == '/') tag.self_closing = true, body.pop_back();
    std::size_t i = 0;
    while (i < body.size() && !std::isspace(static_cast<unsigned char>(body[i]))) ++i;
    tag.name = body.substr(0, i);
    while (i < body.size()) {
      while (i < body.size() && std::isspace(static_cast<unsigned char>(body[i]))) ++i;
      if (i == body.size()) break;
      const std::size_t eq = body.find('=', i);
      if (eq == std::string::npos || eq + 1 >= body.size() || (body[eq + 1] != '"' && body[eq + 1] != '\''))
        fail(tag.line, "<" + tag.name + ">: malformed attribute");
      const std::size_t q = body.find(body[eq + 1], eq + 2);
      if (q == std::string::npos) fail(tag.line, "<" + tag.name + ">: unterminated attribute value");
      std::string key = body.substr(i, eq - i);
      while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.pop_back();
      tag.attributes[key] = body.substr(eq + 2, q - eq - 2);
      i = q + 1;
    }
    pos = tag.end;
    return true;
  }
  const std::string& text() const { return s_; }

 private:
  const std::string& s_;
  std::string file_;
  int line_ = 1;
  std::size_t counted_ = 0;
};

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

// Decodes base64 (no white space); '=' ends a group. False on a bad character.
bool base64_decode(const std::string& in, std::vector<unsigned char>& out) {
  unsigned bits = 0;
  int nbits = 0;
  for (char c : in) {
    if (c == '=') {
      nbits = 0;
      continue;
    }
    const int v = base64_value(c);
    if (v < 0) return false;
    bits = (bits << 6) | static_cast<unsigned>(v);
    nbits += 6;
    if (nbits >= 8) {
      nbits -= 8;
      out.push_back(static_cast<unsigned char>((bits >> nbits) & 0xff));
    }
  }
  return true;
}

struct ArrayText {
  Tag tag;
  std::string body;
  int body_line = 0;
};

double read_scalar(const unsigned char* p, const std::string& type) {
  auto get = [&](auto x) {
    std::memcpy(&x, p, sizeof x);
    return static_cast<double>(x);
  };
  if (type == "Float32") return get(float{});
  if (type == "Float64") return get(double{});
  if (type == "Int8") return get(std::int8_t{});
  if (type == "UInt8") return get(std::uint8_t{});
  if (type == "Int16") return get(std::int16_t{});
  if (type == "UInt16") return get(std::uint16_t{});
  if (type == "Int32") return get(std::int32_t{});
  if (type == "UInt32") return get(std::uint32_t{});
  if (type == "Int64") return get(std::int64_t{});
  return get(std::uint64_t{});
}

int type_size(const std::string& type) {
  static const std::map<std::string, int> sizes = {{"Float32", 4}, {"Float64", 8}, {"Int8", 1},  {"UInt8", 1},
                                                   {"Int16", 2},   {"UInt16", 2},  {"Int32", 4}, {"UInt32", 4},
                                                   {"Int64", 8},   {"UInt64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

class VtuParser {
 public:
  VtuParser(const std::string& text, const std::string& file) : x_(text, file), file_(file) {}
  VtkLegacy parse();

 private:
  std::vector<double> values(const ArrayText& a, std::size_t count);
  std::vector<double> binary_values(const ArrayText& a, const std::string& type, const std::string& name);
  ArrayText array_at(std::size_t& pos, const Tag& tag);
  void cells(const std::map<std::string, ArrayText>& arrays, int line);

  XmlScanner x_;
  std::string file_;
  std::string header_type_ = "UInt32";
  long long points_ = -1, cells_ = -1;
  VtkLegacy out_;
};

ArrayText VtuParser::array_at(std::size_t& pos, const Tag& tag) {
  ArrayText a{tag, {}, 0};
  if (tag.self_closing) return a;
  const std::size_t close = x_.text().find("</DataArray>", pos);
  if (close == std::string::npos) x_.fail(tag.line, "<DataArray> without </DataArray>");
  a.body = x_.text().substr(pos, close - pos);
  a.body_line = tag.line;
  pos = close;
  return a;
}

std::vector<double> VtuParser::binary_values(const ArrayText& a, const std::string& type, const std::string& name) {
  std::string b64;
  for (char c : a.body)
    if (!std::isspace(static_cast<unsigned char>(c))) b64.push_back(c);
  const std::size_t hb = header_type_ == "UInt64" ? 8 : 4, hchars = 4 * ((hb + 2) / 3);
  std::vector<unsigned char> header, data;
  if (b64.size() < hchars || !base64_decode(b64.substr(0, hchars), header) || header.size() < hb)
    x_.fail(a.body_line, "DataArray '" + name + "': bad base64 header");
  // VTK encodes the header and the data as two base64 streams (the header's ends in '='); some
  // writers encode them as one.
  const bool separate = b64[hchars - 1] == '=';
  if (!base64_decode(separate ? b64.substr(hchars) : b64, data))
    x_.fail(a.body_line, "DataArray '" + name + "': a character that is not base64");
  if (!separate) data.erase(data.begin(), data.begin() + static_cast<long>(std::min(hb, data.size())));
  const double bytes = read_scalar(header.data(), header_type_ == "UInt64" ? "UInt64" : "UInt32");
  const int size = type_size(type);
  if (bytes > static_cast<double>(data.size()) || static_cast<long long>(bytes) % size != 0)
    x_.fail(a.body_line, "DataArray '" + name + "': the header gives " +
                             std::to_string(static_cast<long long>(bytes)) + " bytes, the data has " +
                             std::to_string(data.size()));
  std::vector<double> v;
  for (std::size_t i = 0; i + size <= static_cast<std::size_t>(bytes); i += size) v.push_back(read_scalar(&data[i], type));
  return v;
}

std::vector<double> VtuParser::values(const ArrayText& a, std::size_t count) {
  const auto& at = a.tag.attributes;
  const std::string name = at.count("Name") ? at.at("Name") : "?";
  const std::string type = at.count("type") ? at.at("type") : "";
  if (type_size(type) == 0) x_.fail(a.tag.line, "DataArray '" + name + "': type '" + type + "' is not read");
  const std::string format = at.count("format") ? at.at("format") : "ascii";
  std::vector<double> v;
  if (format == "binary") {
    v = binary_values(a, type, name);
  } else if (format == "ascii") {
    std::istringstream in(a.body);
    TextReader ts(in, file_);
    std::string t;
    while (ts.next(t)) {
      char* end = nullptr;
      const double d = std::strtod(t.c_str(), &end);
      if (end == t.c_str() || *end != '\0')
        x_.fail(a.body_line + ts.line() - 1, "DataArray '" + name + "': '" + t + "' is not a number");
      v.push_back(d);
    }
  } else {
    x_.fail(a.tag.line, "DataArray '" + name + "': format '" + format + "' is not read (ascii or binary)");
  }
  if (v.size() != count)
    x_.fail(a.tag.line, "DataArray '" + name + "': " + std::to_string(v.size()) + " values, expected " +
                            std::to_string(count));
  return v;
}

void VtuParser::cells(const std::map<std::string, ArrayText>& arrays, int line) {
  for (const char* n : {"connectivity", "offsets", "types"})
    if (!arrays.count(n)) x_.fail(line, std::string("<Cells> without the DataArray '") + n + "'");
  const auto offsets = values(arrays.at("offsets"), static_cast<std::size_t>(cells_));
  const auto types = values(arrays.at("types"), static_cast<std::size_t>(cells_));
  long long prev = 0;
  for (double o : offsets) {
    if (!(o >= static_cast<double>(prev)) || o > 1e9) x_.fail(arrays.at("offsets").tag.line, "offsets are not increasing");
    if (o != static_cast<double>(static_cast<long long>(o))) x_.fail(arrays.at("offsets").tag.line, "offset " + std::to_string(o) + " is not an integer");
    prev = static_cast<long long>(o);
  }
  // VTK cell types are unsigned chars; anything else would not convert to int safely.
  for (double t : types)
    if (!(t >= 0 && t <= 255) || t != static_cast<double>(static_cast<int>(t)))
      x_.fail(arrays.at("types").tag.line, "cell type " + std::to_string(t) + " is not a VTK cell type (0..255)");
  const auto conn = values(arrays.at("connectivity"), static_cast<std::size_t>(prev));
  const int cline = arrays.at("connectivity").tag.line;
  for (double id : conn)
    if (!(id >= 0 && id < static_cast<double>(points_)) || id != static_cast<long long>(id))
      x_.fail(cline, "connectivity: point id " + std::to_string(id) + " is outside 0.." + std::to_string(points_ - 1));
  std::size_t k = 0;
  for (long long c = 0; c < cells_; ++c) {
    std::vector<int> ids;
    for (; k < static_cast<std::size_t>(offsets[c]); ++k) ids.push_back(static_cast<int>(conn[k]));
    out_.add_cell(static_cast<int>(types[c]), ids);
    out_.cell_lines.back() = cline;
  }
}

VtkLegacy VtuParser::parse() {
  std::size_t pos = 0;
  Tag tag;
  std::string section;  // Points, Cells, CellData, PointData
  std::map<std::string, ArrayText> cell_arrays;
  int cells_line = 0, pieces = 0;
  bool grid = false;
  while (x_.next(pos, tag)) {
    const auto& at = tag.attributes;
    if (tag.name == "VTKFile") {
      if (!at.count("type") || at.at("type") != "UnstructuredGrid")
        x_.fail(tag.line, "not an unstructured grid (VTKFile type '" + (at.count("type") ? at.at("type") : "") + "')");
      if (at.count("compressor")) x_.fail(tag.line, "compressed data (" + at.at("compressor") + ") is not read");
      if (at.count("byte_order") && at.at("byte_order") != "LittleEndian") x_.fail(tag.line, "big-endian data is not read");
      if (at.count("header_type")) header_type_ = at.at("header_type");
      if (header_type_ != "UInt32" && header_type_ != "UInt64") x_.fail(tag.line, "header_type " + header_type_);
      grid = true;
    } else if (tag.name == "Piece") {
      if (++pieces > 1) x_.fail(tag.line, "more than one <Piece> (one is read)");
      if (!at.count("NumberOfPoints") || !at.count("NumberOfCells")) x_.fail(tag.line, "<Piece> without NumberOfPoints and NumberOfCells");
      points_ = std::atoll(at.at("NumberOfPoints").c_str());
      cells_ = std::atoll(at.at("NumberOfCells").c_str());
      if (points_ < 0 || cells_ < 0 || points_ > (1 << 30) || cells_ > (1 << 30)) x_.fail(tag.line, "bad NumberOfPoints or NumberOfCells");
    } else if (tag.name == "AppendedData") {
      x_.fail(tag.line, "appended data is not read (write inline ascii or binary)");
    } else if (tag.name == "Points" || tag.name == "Cells" || tag.name == "CellData" || tag.name == "PointData") {
      if (points_ < 0) x_.fail(tag.line, "<" + tag.name + "> outside a <Piece>");
      section = tag.self_closing ? "" : tag.name;
      if (tag.name == "Cells") cells_line = tag.line;
    } else if (tag.name == "/Cells") {
      cells(cell_arrays, cells_line);
      section.clear();
    } else if (!tag.name.empty() && tag.name[0] == '/') {
      if (tag.name == "/" + section) section.clear();
    } else if (tag.name == "DataArray" && !section.empty()) {
      const ArrayText a = array_at(pos, tag);
      const std::string name = at.count("Name") ? at.at("Name") : "";
      const int comps = at.count("NumberOfComponents") ? std::atoi(at.at("NumberOfComponents").c_str()) : 1;
      if (comps < 1 || comps > 1000) x_.fail(tag.line, "DataArray '" + name + "': bad NumberOfComponents");
      if (section == "Points") {
        if (comps != 3) x_.fail(tag.line, "Points with " + std::to_string(comps) + " components");
        const auto v = values(a, 3 * static_cast<std::size_t>(points_));
        for (long long i = 0; i < points_; ++i) out_.points.push_back({v[3 * i], v[3 * i + 1], v[3 * i + 2]});
      } else if (section == "Cells") {
        cell_arrays[name] = a;
      } else {
        const bool cell = section == "CellData";
        if (name.empty() || name.find_first_of(" \t") != std::string::npos)
          x_.fail(tag.line, "a data array needs a name without spaces");
        const auto n = static_cast<std::size_t>(cell ? cells_ : points_) * comps;
        (cell ? out_.cell_data : out_.point_data).push_back({name, comps, values(a, n)});
      }
    }
  }
  if (!grid) throw Error(file_ + ": not a VTK XML file (no <VTKFile>)");
  if (pieces == 0) throw Error(file_ + ": no <Piece>");
  if (static_cast<long long>(out_.points.size()) != points_) throw Error(file_ + ": no <Points>");
  if (out_.num_cells() != cells_) throw Error(file_ + ": no <Cells>");
  out_.title = "VTK XML " + file_;
  return std::move(out_);
}

}  // namespace

VtkLegacy parse_vtu(const std::string& text, const std::string& file_name) { return VtuParser(text, file_name).parse(); }

VtkLegacy read_vtu(const std::string& path) {
  std::ifstream f = open_input(path);
  std::ostringstream s;
  s << f.rdbuf();
  return parse_vtu(s.str(), path);
}

}  // namespace hexable::io
