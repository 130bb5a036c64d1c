#include "core/io/vtk_legacy.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>

#include "core/io/text_reader.h"
#include "core/util/error.h"

namespace hexable::io {

void VtkLegacy::add_cell(int vtk_type, std::span<const int> ids) {
  cell_vertices.insert(cell_vertices.end(), ids.begin(), ids.end());
  cell_offsets.push_back(static_cast<int>(cell_vertices.size()));
  cell_types.push_back(vtk_type);
  cell_lines.push_back(0);
}

namespace {

const VtkArray* find_array(const std::vector<VtkArray>& arrays, const std::string& name) {
  for (const auto& a : arrays)
    if (a.name == name) return &a;
  return nullptr;
}

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// Keywords that start a dataset attribute; METADATA blocks are skipped up to the next of these.
bool is_attribute_keyword(const std::string& k) {
  static const char* const keys[] = {"SCALARS", "VECTORS", "NORMALS", "TENSORS", "FIELD",
                                     "COLOR_SCALARS", "TEXTURE_COORDINATES", "LOOKUP_TABLE",
                                     "CELL_DATA", "POINT_DATA", "POINTS", "CELLS", "CELL_TYPES"};
  return std::any_of(std::begin(keys), std::end(keys), [&](const char* s) { return k == s; });
}

class Parser {
 public:
  Parser(TextReader& ts, VtkLegacy& out) : ts_(ts), out_(out) {}

  void run() {
    expect("DATASET");
    const std::string kind = ts_.token("the dataset type");
    if (upper(kind) != "UNSTRUCTURED_GRID")
      ts_.fail("only DATASET UNSTRUCTURED_GRID is supported, found '" + kind + "'");
    std::string key;
    while (ts_.next(key)) section(upper(key));
    finish();
  }

 private:
  void expect(const char* keyword) {
    std::string t;
    // A FIELD block may precede DATASET (e.g. TIME); it carries no mesh data.
    while (ts_.next(t) && upper(t) == "FIELD") {
      std::vector<VtkArray> ignored;
      field(ignored, -1);
    }
    if (upper(t) != keyword) ts_.fail(std::string("expected ") + keyword + ", found '" + t + "'");
  }

  void section(const std::string& key) {
    if (key == "POINTS") return points();
    if (key == "CELLS") return cells();
    if (key == "CELL_TYPES") return cell_types();
    if (key == "CELL_DATA" || key == "POINT_DATA") {
      const long long n = ts_.count("the number of tuples");
      const long long expected = key == "CELL_DATA" ? cells_declared_ : points_declared_;
      if (expected >= 0 && n != expected)
        ts_.fail(key + " " + std::to_string(n) + " does not match the " +
                 (key == "CELL_DATA" ? "cell" : "point") + " count " + std::to_string(expected));
      target_ = key == "CELL_DATA" ? &out_.cell_data : &out_.point_data;
      tuples_ = n;
      return;
    }
    if (key == "METADATA") return skip_metadata();
    if (!is_attribute_keyword(key)) ts_.fail("unknown keyword '" + key + "'");
    if (!target_) ts_.fail(key + " before CELL_DATA or POINT_DATA");
    if (key == "FIELD") return field(*target_, tuples_);
    if (key == "LOOKUP_TABLE") return lookup_table_definition();
    attribute(key);
  }

  void points() {
    if (points_declared_ >= 0) ts_.fail("a second POINTS section");
    points_declared_ = ts_.count("the number of points");
    ts_.token("the point data type");
    for (long long i = 0; i < points_declared_; ++i) {
      std::array<double, 3> p{};
      for (auto& x : p) x = ts_.real("a point coordinate");
      out_.points.push_back(p);
    }
  }

  void cells() {
    if (cells_declared_ >= 0) ts_.fail("a second CELLS section");
    const long long n = ts_.count("the number of cells");
    const long long size = ts_.count("the size of the cell list");
    std::string t;
    if (ts_.peek(t) && upper(t) == "OFFSETS") return cells_offsets_layout(n, size);
    cells_declared_ = n;
    long long total = 0;
    for (long long c = 0; c < n; ++c) {
      const long long k = ts_.count("the vertex count of a cell");
      const int line = ts_.line();
      total += k + 1;
      if (total > size) ts_.fail("cell " + std::to_string(c) + " overruns the CELLS size " + std::to_string(size));
      for (long long i = 0; i < k; ++i) out_.cell_vertices.push_back(static_cast<int>(ts_.count("a vertex id")));
      out_.cell_offsets.push_back(static_cast<int>(out_.cell_vertices.size()));
      out_.cell_lines.push_back(line);
    }
    if (total != size)
      ts_.fail("CELLS size " + std::to_string(size) + " but the cells hold " + std::to_string(total) + " numbers");
  }

  // VTK 5.1 writes `CELLS n_offsets n_ids`, then `OFFSETS type` and `CONNECTIVITY type` lists.
  void cells_offsets_layout(long long n_offsets, long long n_ids) {
    ts_.token("OFFSETS");
    ts_.token("the offsets type");
    if (n_offsets < 1) ts_.fail("CELLS with OFFSETS needs at least one offset");
    cells_declared_ = n_offsets - 1;
    std::vector<int> lines;
    for (long long i = 0; i < n_offsets; ++i) {
      const long long o = ts_.count("an offset");
      if (o > n_ids || (i == 0 && o != 0) || (i > 0 && o < out_.cell_offsets.back()))
        ts_.fail("offset " + std::to_string(o) + " is not increasing within 0.." + std::to_string(n_ids));
      if (i > 0) out_.cell_offsets.push_back(static_cast<int>(o));
      lines.push_back(ts_.line());
    }
    if (out_.cell_offsets.back() != n_ids) ts_.fail("the last offset is not the connectivity size");
    const std::string k = ts_.token("CONNECTIVITY");
    if (upper(k) != "CONNECTIVITY") ts_.fail("expected CONNECTIVITY, found '" + k + "'");
    ts_.token("the connectivity type");
    for (long long i = 0; i < n_ids; ++i) out_.cell_vertices.push_back(static_cast<int>(ts_.count("a vertex id")));
    out_.cell_lines.assign(lines.begin() + 1, lines.end());
  }

  void cell_types() {
    const long long n = ts_.count("the number of cell types");
    if (n != cells_declared_)
      ts_.fail("CELL_TYPES " + std::to_string(n) + " does not match CELLS " + std::to_string(std::max(0ll, cells_declared_)));
    for (long long c = 0; c < n; ++c) out_.cell_types.push_back(ts_.int32("a cell type"));
  }

  void attribute(const std::string& key) {
    VtkArray a;
    a.name = ts_.token("the array name");
    if (key == "COLOR_SCALARS") {
      a.components = static_cast<int>(ts_.count("the number of components"));
    } else if (key == "TEXTURE_COORDINATES") {
      a.components = static_cast<int>(ts_.count("the texture dimension"));
      ts_.token("the data type");
    } else {
      ts_.token("the data type");
      a.components = key == "VECTORS" || key == "NORMALS" ? 3 : key == "TENSORS" ? 9 : 1;
    }
    if (key == "SCALARS") {
      // `SCALARS name type [ncomp]` is always followed by `LOOKUP_TABLE name` (VTK file formats).
      std::string t = ts_.token("LOOKUP_TABLE");
      if (TextReader::is_integer(t)) {
        ts_.unget(t);
        a.components = static_cast<int>(ts_.count("the number of components"));
        t = ts_.token("LOOKUP_TABLE");
      }
      if (upper(t) != "LOOKUP_TABLE") ts_.fail("expected LOOKUP_TABLE after SCALARS, found '" + t + "'");
      ts_.token("the lookup table name");
    }
    read_values(a, tuples_);
    target_->push_back(std::move(a));
  }

  void field(std::vector<VtkArray>& into, long long expected_tuples) {
    ts_.token("the field name");
    const long long n = ts_.count("the number of field arrays");
    for (long long i = 0; i < n; ++i) {
      VtkArray a;
      a.name = ts_.token("the array name");
      a.components = static_cast<int>(ts_.count("the number of components"));
      const long long tuples = ts_.count("the number of tuples");
      if (expected_tuples >= 0 && tuples != expected_tuples)
        ts_.fail("field array '" + a.name + "' has " + std::to_string(tuples) + " tuples, expected " +
                 std::to_string(expected_tuples));
      ts_.token("the data type");
      read_values(a, tuples);
      into.push_back(std::move(a));
    }
  }

  void read_values(VtkArray& a, long long tuples) {
    if (a.components < 1) ts_.fail("array '" + a.name + "' has no components");
    const long long n = tuples * a.components;
    if (n >= (1ll << 31)) ts_.fail("array '" + a.name + "' is too large");
    for (long long i = 0; i < n; ++i) a.values.push_back(ts_.real("an array value"));
  }

  void lookup_table_definition() {
    ts_.token("the lookup table name");
    const long long n = ts_.count("the lookup table size");
    for (long long i = 0; i < 4 * n; ++i) ts_.real("a lookup table colour");
  }

  void skip_metadata() {
    std::string t;
    while (ts_.peek(t) && !is_attribute_keyword(upper(t))) ts_.next(t);
  }

  void finish() {
    if (cells_declared_ >= 0 && static_cast<long long>(out_.cell_types.size()) != cells_declared_)
      ts_.fail("CELLS without CELL_TYPES");
    const int np = static_cast<int>(out_.points.size());
    const auto sized = [&](const std::vector<VtkArray>& arrays, long long tuples, const char* what) {
      for (const auto& a : arrays)
        if (static_cast<long long>(a.values.size()) != tuples * a.components)
          ts_.fail(std::string(what) + " array '" + a.name + "' does not have one tuple per " +
                   (what[0] == 'c' ? "cell" : "point"));
    };
    sized(out_.cell_data, out_.num_cells(), "cell data");
    sized(out_.point_data, np, "point data");
    for (int c = 0; c < out_.num_cells(); ++c)
      for (const int v : out_.cell(c))
        if (v < 0 || v >= np)
          throw Error(ts_.file() + ":" + std::to_string(out_.cell_lines[c]) + ": cell " +
                      std::to_string(c) + " has vertex id " + std::to_string(v) + " but there are " +
                      std::to_string(np) + " points");
  }

  TextReader& ts_;
  VtkLegacy& out_;
  long long points_declared_ = -1, cells_declared_ = -1;
  std::vector<VtkArray>* target_ = nullptr;
  long long tuples_ = 0;
};

}  // namespace

const VtkArray* VtkLegacy::find_cell_data(const std::string& name) const { return find_array(cell_data, name); }
const VtkArray* VtkLegacy::find_point_data(const std::string& name) const { return find_array(point_data, name); }

VtkLegacy read_vtk_legacy(const std::string& path) {
  std::ifstream f = open_input(path);
  return read_vtk_legacy(f, path);
}

VtkLegacy read_vtk_legacy(std::istream& in, const std::string& file_name) {
  // The first three lines (version, title, encoding) are free text; they are read by line and
  // replaced by empty lines so that the token reader keeps the true line numbers.
  std::string header, title, encoding;
  std::getline(in, header);
  std::getline(in, title);
  std::getline(in, encoding);
  if (header.rfind("# vtk DataFile Version", 0) != 0)
    throw Error(file_name + ":1: not a legacy VTK file (expected '# vtk DataFile Version')");
  const auto trim = [](std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(s.begin());
    return s;
  };
  if (upper(trim(encoding)) != "ASCII")
    throw Error(file_name + ":3: only ASCII legacy VTK is supported, found '" + trim(encoding) + "'");
  std::stringstream body;
  body << "\n\n\n" << in.rdbuf();
  TextReader ts(body, file_name);
  VtkLegacy out;
  out.title = trim(title);
  Parser(ts, out).run();
  return out;
}

namespace {

void write_arrays(std::ostream& out, const std::vector<VtkArray>& arrays, int tuples) {
  std::vector<const VtkArray*> field;
  char buf[32];
  const auto values = [&](const VtkArray& a) {
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.17g", a.values[i]);
      out << buf << ((i + 1) % a.components == 0 ? '\n' : ' ');
    }
  };
  for (const auto& a : arrays) {
    if (a.name.empty() || std::any_of(a.name.begin(), a.name.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
      throw Error("VTK array name '" + a.name + "' is empty or contains white space");
    if (a.components < 1 || a.values.size() != static_cast<std::size_t>(tuples) * a.components)
      throw Error("VTK array '" + a.name + "' has " + std::to_string(a.values.size()) + " values for " +
                  std::to_string(tuples) + " tuples of " + std::to_string(a.components));
    if (a.components > 4) {
      field.push_back(&a);
      continue;
    }
    out << "SCALARS " << a.name << " double " << a.components << "\nLOOKUP_TABLE default\n";
    values(a);
  }
  if (field.empty()) return;
  out << "FIELD FieldData " << field.size() << "\n";
  for (const VtkArray* a : field) {
    out << a->name << " " << a->components << " " << tuples << " double\n";
    values(*a);
  }
}

}  // namespace

void write_vtk_legacy(std::ostream& out, const VtkLegacy& vtk) {
  const int n = vtk.num_cells();
  if (vtk.cell_offsets.size() != static_cast<std::size_t>(n) + 1)
    throw Error("VTK cell offsets do not match the cell types");
  out << "# vtk DataFile Version 2.0\n" << (vtk.title.empty() ? "hexable" : vtk.title)
      << "\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " << vtk.points.size() << " double\n";
  char buf[96];
  for (const auto& p : vtk.points) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    out << buf;
  }
  out << "CELLS " << n << " " << vtk.cell_vertices.size() + n << "\n";
  for (int c = 0; c < n; ++c) {
    out << vtk.cell(c).size();
    for (const int v : vtk.cell(c)) out << " " << v;
    out << "\n";
  }
  out << "CELL_TYPES " << n << "\n";
  for (const int t : vtk.cell_types) out << t << "\n";
  if (!vtk.cell_data.empty()) {
    out << "CELL_DATA " << n << "\n";
    write_arrays(out, vtk.cell_data, n);
  }
  if (!vtk.point_data.empty()) {
    out << "POINT_DATA " << vtk.points.size() << "\n";
    write_arrays(out, vtk.point_data, static_cast<int>(vtk.points.size()));
  }
}

std::string write_vtk_legacy(const VtkLegacy& vtk) {
  std::ostringstream s;
  write_vtk_legacy(s, vtk);
  return s.str();
}

}  // namespace hexable::io
