// Fuzz target: the tet mesh readers (byte 0 picks VTK, MEDIT or OVM) and the field built on
// what they read. Either the input is rejected with hexable::Error, or the mesh validates, its
// field (frames and matchings from a VTK file, else identity frames) is consistent and has a
// singularity graph, and writing the field file and reading it back gives the same tetrahedra,
// frames and matchings.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/field/field_io.h"
#include "core/field/singularity_graph.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  using namespace hexable;
  try {
    FieldFile f;
    switch (data[0] % 3) {
      case 0: f = field_from_vtk(io::read_vtk_legacy(in, "fuzz.vtk"), "fuzz.vtk"); break;
      case 1: f.mesh = tet_mesh_from_medit(io::read_medit(in, "fuzz.mesh"), "fuzz.mesh").mesh; break;
      default: f.mesh = tet_mesh_from_ovm(io::read_ovm(in, "fuzz.ovm"), "fuzz.ovm").mesh; break;
    }
    validate(f.mesh);
    if (f.frames.empty()) f.frames.assign(f.mesh.num_tets(), Quat{1, 0, 0, 0});
    const OctField field = f.field("fuzz");
    validate(f.mesh, field);
    field_singularity_graph(f.mesh, field);
    std::istringstream again(write_field_vtk(f.mesh, field));
    const FieldFile back = field_from_vtk(io::read_vtk_legacy(again, "again.vtk"), "again.vtk");
    if (back.mesh.tets != f.mesh.tets || back.frames != field.frames || back.matching != field.matching)
      __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
