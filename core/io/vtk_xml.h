// VTK XML unstructured grids (`.vtu`, VTKFile type="UnstructuredGrid", one Piece) read into the
// legacy struct, so that every reader of legacy VTK (tet meshes, fields, hex meshes) reads them
// too. DataArrays in `ascii` or inline `binary` (base64, uncompressed, little-endian, UInt32 or
// UInt64 headers); compressed and appended data are errors. docs/formats.md, "VTK XML .vtu".
#pragma once
#include <string>

#include "core/io/vtk_legacy.h"

namespace hexable::io {

// Points, cells (connectivity, offsets, types) and the CellData / PointData arrays. Errors name
// the file and line: malformed XML, a missing or short array, ids out of range, unsupported
// encodings.
VtkLegacy read_vtu(const std::string& path);
VtkLegacy parse_vtu(const std::string& text, const std::string& file_name);

}  // namespace hexable::io
