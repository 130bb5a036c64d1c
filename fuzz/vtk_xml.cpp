// Fuzz target: the VTK XML .vtu reader on arbitrary bytes. Either it throws hexable::Error, or
//  - what it read, written as an ascii .vtu by the writer below (hexable writes no .vtu; this
//    one shares no code with the reader) and read back, has every point, every cell (type and
//    vertex ids) and every cell and point data array (name, components, values) unchanged;
//  - written as legacy VTK (unless the writer refuses an array name with white space, which the
//    .vtu reader allows) and read back it is unchanged too, and the text is stable;
//  - the tet mesh is rejected with hexable::Error, or it has the tetrahedra (type 10, 4 ids) of
//    the file in file order at their points' positions, and written as VTK it reads back the same.
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/vtk_xml.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"
#include "fuzz/tet_mesh_check.h"
#include "fuzz/vtk_compare.h"

namespace {

using hexable::io::VtkArray;
using hexable::io::VtkLegacy;

std::string real(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// One ascii DataArray; a name holding '"' (read from a '-quoted attribute) is quoted with '.
std::string data_array(const std::string& name, const char* type, int components, const std::vector<std::string>& values) {
  const char q = name.find('"') == std::string::npos ? '"' : '\'';
  std::string s = std::string("<DataArray type=\"") + type + "\" Name=" + q + name + q + " NumberOfComponents=\"" +
                  std::to_string(components) + "\" format=\"ascii\">\n";
  for (const std::string& v : values) s += v + "\n";
  return s + "</DataArray>\n";
}

std::string arrays(const char* section, const std::vector<VtkArray>& list) {
  std::string s = std::string("<") + section + ">\n";
  for (const VtkArray& a : list) {
    std::vector<std::string> v;
    for (double x : a.values) v.push_back(real(x));
    s += data_array(a.name, "Float64", a.components, v);
  }
  return s + "</" + section + ">\n";
}

std::string write_vtu(const VtkLegacy& g) {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                  "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" + std::to_string(g.points.size()) +
                  "\" NumberOfCells=\"" + std::to_string(g.num_cells()) + "\">\n";
  std::vector<std::string> points, conn, offsets, types;
  for (const auto& p : g.points) points.push_back(real(p[0]) + " " + real(p[1]) + " " + real(p[2]));
  for (int v : g.cell_vertices) conn.push_back(std::to_string(v));
  for (int c = 0; c < g.num_cells(); ++c) {
    offsets.push_back(std::to_string(g.cell_offsets[c + 1]));
    types.push_back(std::to_string(g.cell_types[c]));
  }
  s += "<Points>\n" + data_array("Points", "Float64", 3, points) + "</Points>\n<Cells>\n" +
       data_array("connectivity", "Int64", 1, conn) + data_array("offsets", "Int64", 1, offsets) +
       data_array("types", "UInt8", 1, types) + "</Cells>\n";
  return s + arrays("CellData", g.cell_data) + arrays("PointData", g.point_data) + "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexable;
  VtkLegacy v;
  try {
    v = io::parse_vtu(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const Error&) {
    return 0;
  }
  try {
    fuzz::require(fuzz::same_grid(v, io::parse_vtu(write_vtu(v), "fuzz")), ".vtu read back differs from what was written");
  } catch (const Error& e) {
    fuzz::fail("the .vtu written does not read back", e.what());
  }
  fuzz::require_legacy_round_trip(v);
  std::vector<std::array<int, 4>> tets;
  for (int c = 0; c < v.num_cells(); ++c)
    if (const auto cell = v.cell(c); v.cell_types[c] == 10 && cell.size() == 4) tets.push_back({cell[0], cell[1], cell[2], cell[3]});
  fuzz::check_built_mesh([&] { return tet_mesh_from_vtk(v, "fuzz").mesh; }, v.points, tets);
  return 0;
}
