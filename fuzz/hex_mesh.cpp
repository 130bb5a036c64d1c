// Fuzz target: a whole hex mesh from arbitrary bytes. The first byte picks the format (legacy
// VTK, MEDIT, OVM), the rest is the file; whatever parses is analysed (topology, links,
// singularity graph, eq. 2.3/2.4), or hexable::Error is thrown. On every mesh accepted whose
// vertex links are all spheres and discs (thesis 2.1.3), eq. 2.3 sums to exactly 0 and eq. 2.4
// equals the Euler characteristic of every boundary component (thesis 2.1.4).
#include <cstdint>
#include <sstream>
#include <string>

#include "core/mesh/hex_analysis.h"
#include "core/mesh/hex_mesh_io.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexable;
  if (size < 1) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    HexMeshInput mesh;
    switch (data[0] % 3) {
      case 0: mesh = hex_mesh_from_vtk(io::read_vtk_legacy(in, "fuzz.vtk"), "fuzz.vtk"); break;
      case 1: mesh = hex_mesh_from_medit(io::read_medit(in, "fuzz.mesh"), "fuzz.mesh"); break;
      default: mesh = hex_mesh_from_ovm(io::read_ovm(in, "fuzz.ovm"), "fuzz.ovm"); break;
    }
    const HexAnalysis a = analyze_hex_mesh(mesh.mesh);
    fuzz::require(a.topo.num_used_vertices() >= 8, "an accepted hex mesh has fewer than 8 used vertices");
    if (!a.nonmanifold_vertices.empty()) return 0;
    fuzz::require(a.hopf_poincare.total().is_zero(), "eq. 2.3 does not sum to 0");
    fuzz::require(!a.quad_hopf_poincare.empty(), "a hex mesh without boundary component");
    for (const QuadHopfPoincare& c : a.quad_hopf_poincare)
      fuzz::require(c.sum == Rational(c.euler_characteristic), "eq. 2.4 differs from the Euler characteristic");
  } catch (const Error&) {
  }
  return 0;
}
