#include "core/io/medit.h"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "core/io/text_reader.h"
#include "core/util/error.h"

namespace hexable::io {

namespace {

struct ElementKind {
  const char* keyword;
  int nodes;
};
constexpr ElementKind kElementKinds[] = {
    {"Edges", 2},     {"Triangles", 3}, {"Quadrilaterals", 4}, {"Tetrahedra", 4},
    {"Pyramids", 5},  {"Prisms", 6},    {"Hexahedra", 8}};

bool starts_keyword(const std::string& t) {
  return !t.empty() && std::isalpha(static_cast<unsigned char>(t[0])) && t != "nan" && t != "inf";
}

int vertex_id(TextReader& ts, long long num_vertices, const std::string& what) {
  const long long id = ts.integer("a vertex id");
  if (id < 1 || id > num_vertices)
    ts.fail(what + ": vertex id " + std::to_string(id) + " is outside 1.." + std::to_string(num_vertices));
  return static_cast<int>(id - 1);
}

}  // namespace

int medit_nodes_per_element(const std::string& keyword) {
  for (const auto& k : kElementKinds)
    if (keyword == k.keyword) return k.nodes;
  return 0;
}

const MeditElements* Medit::find(const std::string& keyword) const {
  for (const auto& s : sections)
    if (s.keyword == keyword) return &s;
  return nullptr;
}

Medit read_medit(const std::string& path) {
  std::ifstream f = open_input(path);
  return read_medit(f, path);
}

Medit read_medit(std::istream& in, const std::string& file_name) {
  TextReader ts(in, file_name);
  ts.set_comment_char('#');
  Medit m;
  std::string key;
  if (!ts.next(key) || key != "MeshVersionFormatted")
    ts.fail("not a MEDIT file (expected MeshVersionFormatted, found '" + key + "')");
  ts.integer("the format version");
  bool have_vertices = false;
  while (ts.next(key)) {
    if (key == "End") break;
    if (key == "Dimension") {
      // The vertices read so far have the old dimension's coordinates.
      if (have_vertices) ts.fail("Dimension after Vertices");
      const long long d = ts.integer("the dimension");
      if (d != 2 && d != 3) ts.fail("Dimension " + std::to_string(d) + " is neither 2 nor 3");
      m.dimension = static_cast<int>(d);
    } else if (key == "Vertices") {
      if (have_vertices) ts.fail("a second Vertices section");
      have_vertices = true;
      const long long n = ts.count("the number of vertices");
      for (long long i = 0; i < n; ++i) {
        std::array<double, 3> p{};
        for (int c = 0; c < m.dimension; ++c) p[c] = ts.real("a vertex coordinate");
        m.vertices.push_back(p);
        m.vertex_refs.push_back(ts.int32("a vertex reference"));
      }
    } else if (const int nodes = medit_nodes_per_element(key); nodes > 0) {
      if (!have_vertices) ts.fail(key + " before Vertices");
      MeditElements s{key, nodes, {}, {}, {}};
      const long long n = ts.count("the number of elements");
      const long long nv = static_cast<long long>(m.vertices.size());
      for (long long i = 0; i < n; ++i) {
        const std::string what = key + " element " + std::to_string(i + 1);
        for (int k = 0; k < nodes; ++k) {
          s.ids.push_back(vertex_id(ts, nv, what));
          if (k == 0) s.lines.push_back(ts.line());
        }
        s.refs.push_back(ts.int32("an element reference"));
      }
      m.sections.push_back(std::move(s));
    } else if (starts_keyword(key)) {
      // A section whose layout this reader does not know (Corners, Ridges, Normals, ...):
      // its body is numbers, so skip to the next keyword.
      std::string t;
      while (ts.peek(t) && !starts_keyword(t)) ts.next(t);
    } else {
      ts.fail("expected a section keyword, found '" + key + "'");
    }
  }
  if (!have_vertices) ts.fail("no Vertices section");
  return m;
}

void write_medit(std::ostream& out, const Medit& m) {
  if (m.vertex_refs.size() != m.vertices.size()) throw Error("MEDIT vertex references do not match the vertices");
  out << "MeshVersionFormatted 2\nDimension " << m.dimension << "\nVertices\n" << m.vertices.size() << "\n";
  char buf[96];
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& p = m.vertices[i];
    if (m.dimension == 2)
      std::snprintf(buf, sizeof buf, "%.17g %.17g %d\n", p[0], p[1], m.vertex_refs[i]);
    else
      std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g %d\n", p[0], p[1], p[2], m.vertex_refs[i]);
    out << buf;
  }
  for (const auto& s : m.sections) {
    if (medit_nodes_per_element(s.keyword) != s.nodes || s.ids.size() != s.refs.size() * s.nodes)
      throw Error("MEDIT section '" + s.keyword + "' is inconsistent");
    out << s.keyword << "\n" << s.size() << "\n";
    for (int i = 0; i < s.size(); ++i) {
      for (const int v : s.element(i)) out << v + 1 << " ";
      out << s.refs[i] << "\n";
    }
  }
  out << "End\n";
}

std::string write_medit(const Medit& m) {
  std::ostringstream s;
  write_medit(s, m);
  return s.str();
}

}  // namespace hexable::io
