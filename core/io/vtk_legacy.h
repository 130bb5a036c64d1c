// Legacy VTK 2.0 ASCII UNSTRUCTURED_GRID at the format level: points, cells of any VTK type and
// the CELL_DATA / POINT_DATA arrays, with no interpretation of the cells. Hex readers
// (core/mesh/) and tet readers build on it. The layout accepted is documented in docs/formats.md.
#pragma once
#include <array>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace hexable::io {

// A data array: `SCALARS name type ncomp` (+ LOOKUP_TABLE), `VECTORS`/`NORMALS` (3 components) or
// one array of a `FIELD` block. Values are tuple-major: values[i * components + c].
struct VtkArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

struct VtkLegacy {
  std::string title;
  std::vector<std::array<double, 3>> points;
  std::vector<int> cell_offsets{0};   // cell c has vertex ids cell_vertices[offsets[c] .. offsets[c+1])
  std::vector<int> cell_vertices;
  std::vector<int> cell_types;        // VTK cell type per cell (1 vertex, 3 line, 5 triangle,
                                      // 9 quad, 10 tetra, 11 voxel, 12 hexahedron, ...)
  std::vector<int> cell_lines;        // the input line each cell was read on (0 if built in code)
  std::vector<VtkArray> cell_data, point_data;

  int num_cells() const { return static_cast<int>(cell_types.size()); }
  std::span<const int> cell(int c) const {
    return {cell_vertices.data() + cell_offsets[c],
            static_cast<std::size_t>(cell_offsets[c + 1] - cell_offsets[c])};
  }
  void add_cell(int vtk_type, std::span<const int> ids);
  const VtkArray* find_cell_data(const std::string& name) const;
  const VtkArray* find_point_data(const std::string& name) const;
};

// Throws hexable::Error "file:line: ..." for malformed input, for vertex ids out of range and for
// data arrays whose size does not match the point or cell count.
VtkLegacy read_vtk_legacy(const std::string& path);
VtkLegacy read_vtk_legacy(std::istream& in, const std::string& file_name);

// Writes ASCII legacy 2.0: 1..4-component arrays as SCALARS, others as one FIELD block.
// Throws hexable::Error for an array name containing white space or a size mismatch.
void write_vtk_legacy(std::ostream& out, const VtkLegacy& vtk);
std::string write_vtk_legacy(const VtkLegacy& vtk);

}  // namespace hexable::io
