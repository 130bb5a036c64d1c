#include "core/io/ovm.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "core/io/text_reader.h"
#include "core/util/error.h"

namespace hexable::io {

void OvmRecords::add(std::span<const int> record, int line) {
  items.insert(items.end(), record.begin(), record.end());
  offsets.push_back(static_cast<int>(items.size()));
  lines.push_back(line);
}

std::vector<int> Ovm::halfface_vertices(int hf) const {
  const auto hes = faces[hf / 2];
  std::vector<int> cycle;
  if (hf % 2 == 0) {
    for (const int he : hes) cycle.push_back(halfedge_from(he));
  } else {
    for (auto it = hes.rbegin(); it != hes.rend(); ++it) cycle.push_back(halfedge_to(*it));
  }
  return cycle;
}

const OvmProperty* Ovm::find_property(const std::string& entity, const std::string& name) const {
  for (const auto& p : properties)
    if (p.entity == entity && p.name == name) return &p;
  return nullptr;
}

namespace {

bool is_property_keyword(const std::string& t) {
  static const char* const keys[] = {"VProp", "EProp", "HEProp", "FProp", "HFProp", "CProp", "MProp"};
  return std::any_of(std::begin(keys), std::end(keys), [&](const char* k) { return t == k; });
}

void expect(TextReader& ts, const char* keyword) {
  const std::string t = ts.token(keyword);
  if (t != keyword) ts.fail(std::string("expected ") + keyword + ", found '" + t + "'");
}

int id_below(TextReader& ts, long long limit, const char* what) {
  const long long id = ts.integer(what);
  if (id < 0 || id >= limit)
    ts.fail(std::string(what) + " " + std::to_string(id) + " is outside 0.." + std::to_string(limit - 1));
  return static_cast<int>(id);
}

void read_records(TextReader& ts, OvmRecords& out, long long limit, const char* what) {
  const long long n = ts.count("the number of records");
  std::vector<int> record;
  for (long long i = 0; i < n; ++i) {
    const long long k = ts.count("the record length");
    const int line = ts.line();
    record.clear();
    for (long long j = 0; j < k; ++j) record.push_back(id_below(ts, limit, what));
    out.add(record, line);
  }
}

// The name is quoted and may contain spaces: "corner vertices".
std::string quoted_name(TextReader& ts) {
  std::string name = ts.token("a quoted property name");
  if (name.front() != '"') ts.fail("expected a quoted property name, found '" + name + "'");
  while (name.size() < 2 || name.back() != '"') name += " " + ts.token("the end of the property name");
  return name.substr(1, name.size() - 2);
}

}  // namespace

Ovm read_ovm(const std::string& path) {
  std::ifstream f = open_input(path);
  return read_ovm(f, path);
}

Ovm read_ovm(std::istream& in, const std::string& file_name) {
  TextReader ts(in, file_name);
  ts.set_comment_char('#');
  Ovm m;
  std::string t;
  if (!ts.next(t) || t != "OVM") ts.fail("not an OpenVolumeMesh file (expected 'OVM ASCII')");
  t = ts.token("ASCII");
  if (t != "ASCII") ts.fail("only OVM ASCII is supported, found 'OVM " + t + "'");
  expect(ts, "Vertices");
  for (long long n = ts.count("the number of vertices"), i = 0; i < n; ++i) {
    std::array<double, 3> p{};
    for (auto& x : p) x = ts.real("a vertex coordinate");
    m.vertices.push_back(p);
  }
  expect(ts, "Edges");
  for (long long n = ts.count("the number of edges"), i = 0; i < n; ++i) {
    const int a = id_below(ts, static_cast<long long>(m.vertices.size()), "vertex id");
    const int b = id_below(ts, static_cast<long long>(m.vertices.size()), "vertex id");
    m.edges.push_back({a, b});
  }
  expect(ts, "Faces");
  read_records(ts, m.faces, 2ll * static_cast<long long>(m.edges.size()), "half-edge id");
  for (int f = 0; f < m.faces.size(); ++f) {
    const auto hes = m.faces[f];
    for (std::size_t i = 0; i < hes.size(); ++i)
      if (m.halfedge_to(hes[i]) != m.halfedge_from(hes[(i + 1) % hes.size()]))
        throw Error(file_name + ":" + std::to_string(m.faces.lines[f]) + ": face " + std::to_string(f) +
                    ": its half-edges do not form a closed cycle");
    if (hes.size() < 3)
      throw Error(file_name + ":" + std::to_string(m.faces.lines[f]) + ": face " + std::to_string(f) +
                  " has fewer than 3 half-edges");
  }
  expect(ts, "Polyhedra");
  read_records(ts, m.polyhedra, 2ll * m.faces.size(), "half-face id");
  while (ts.next(t)) {
    if (!is_property_keyword(t)) ts.fail("expected a property block (VProp, EProp, ...), found '" + t + "'");
    OvmProperty p;
    p.entity = t;
    p.line = ts.line();
    p.type = ts.token("the property type");
    p.name = quoted_name(ts);
    while (ts.peek(t) && !is_property_keyword(t)) {
      ts.next(t);
      p.tokens.push_back(t);
      p.token_lines.push_back(ts.line());
    }
    m.properties.push_back(std::move(p));
  }
  return m;
}

void write_ovm(std::ostream& out, const Ovm& m) {
  out << "OVM ASCII\nVertices\n" << m.vertices.size() << "\n";
  char buf[96];
  for (const auto& p : m.vertices) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    out << buf;
  }
  out << "Edges\n" << m.edges.size() << "\n";
  for (const auto& e : m.edges) out << e[0] << " " << e[1] << "\n";
  const auto records = [&](const char* name, const OvmRecords& r) {
    out << name << "\n" << r.size() << "\n";
    for (int i = 0; i < r.size(); ++i) {
      out << r[i].size();
      for (const int x : r[i]) out << " " << x;
      out << "\n";
    }
  };
  records("Faces", m.faces);
  records("Polyhedra", m.polyhedra);
  for (const auto& p : m.properties) {
    out << p.entity << " " << p.type << " \"" << p.name << "\"\n";
    for (const auto& t : p.tokens) out << t << "\n";
  }
}

std::string write_ovm(const Ovm& m) {
  std::ostringstream s;
  write_ovm(s, m);
  return s.str();
}

}  // namespace hexable::io
