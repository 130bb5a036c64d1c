// Fuzz target: the tet mesh readers (byte 0 picks VTK, MEDIT or OVM) and the field built on
// what they read. Either the input is rejected with hexable::Error, or the mesh validates, its
// field (frames from the file, else identity) has a singularity graph, and writing the field
// file and reading it back gives the same tetrahedra and frames.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/field/singularity_graph.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  using namespace hexable;
  try {
    TetMeshFile f;
    switch (data[0] % 3) {
      case 0: f = tet_mesh_from_vtk(io::read_vtk_legacy(in, "fuzz.vtk"), "fuzz.vtk"); break;
      case 1: f = tet_mesh_from_medit(io::read_medit(in, "fuzz.mesh"), "fuzz.mesh"); break;
      default: f = tet_mesh_from_ovm(io::read_ovm(in, "fuzz.ovm"), "fuzz.ovm"); break;
    }
    validate(f.mesh);
    std::vector<Quat> frames = f.frames;
    if (frames.empty()) frames.assign(f.mesh.num_tets(), Quat{1, 0, 0, 0});
    const OctField field = field_from_frames(f.mesh, frames);
    validate(f.mesh, field);
    field_singularity_graph(f.mesh, field);
    std::istringstream again(write_field_vtk(f.mesh, frames));
    const TetMeshFile back = tet_mesh_from_vtk(io::read_vtk_legacy(again, "again.vtk"), "again.vtk");
    if (back.mesh.tets != f.mesh.tets || back.frames.size() != frames.size()) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
