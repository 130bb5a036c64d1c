// Fuzz target: the gmsh .msh reader on arbitrary bytes, then the tet mesh built from it. Either
// the reader throws hexable::Error, or
//  - what it read, written as .msh 2.2 by the writer below (hexable has no .msh writer; this one
//    shares no code with the reader) and read back, has every node's coordinates and every
//    element (type, node ids, physical and elementary tag) unchanged, the element types in the
//    same order (types with no element aside: a 4.1 block may be empty, 2.2 has no blocks);
//  - the tet mesh is rejected with hexable::Error, or it has the tetrahedra (type 4) of the
//    file in file order at their nodes' positions, and written as VTK it reads back the same.
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/gmsh_msh.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"
#include "fuzz/tet_mesh_check.h"

namespace {

using hexable::io::Msh;
using hexable::io::MshElements;

// gmsh's 2.2 ASCII layout: node tags 1..n in file order, elements with two tags (physical,
// elementary), coordinates with 17 significant digits (every finite double reads back exactly).
std::string write_msh22(const Msh& m) {
  std::string s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + std::to_string(m.points.size()) + "\n";
  char buf[96];
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%zu %.17g %.17g %.17g\n", i + 1, m.points[i][0], m.points[i][1], m.points[i][2]);
    s += buf;
  }
  std::size_t count = 0;
  for (const MshElements& b : m.types) count += static_cast<std::size_t>(b.size());
  s += "$EndNodes\n$Elements\n" + std::to_string(count) + "\n";
  std::size_t tag = 0;
  for (const MshElements& b : m.types)
    for (int i = 0; i < b.size(); ++i) {
      s += std::to_string(++tag) + " " + std::to_string(b.type) + " 2 " + std::to_string(b.physical[i]) + " " +
           std::to_string(b.entity[i]);
      for (int v : b.element(i)) s += " " + std::to_string(v + 1);
      s += "\n";
    }
  return s + "$EndElements\n";
}

std::vector<const MshElements*> nonempty(const Msh& m) {
  std::vector<const MshElements*> out;
  for (const MshElements& b : m.types)
    if (b.size() > 0) out.push_back(&b);
  return out;
}

bool same_msh(const Msh& a, const Msh& b) {
  const auto x = nonempty(a), y = nonempty(b);
  if (!hexable::fuzz::same_reals(a.points, b.points) || x.size() != y.size()) return false;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k]->type != y[k]->type || x[k]->nodes != y[k]->nodes || x[k]->ids != y[k]->ids ||
        x[k]->physical != y[k]->physical || x[k]->entity != y[k]->entity)
      return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexable;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  Msh msh;
  try {
    msh = io::read_msh(in, "fuzz");
  } catch (const Error&) {
    return 0;
  }
  std::istringstream again(write_msh22(msh));
  try {
    fuzz::require(same_msh(msh, io::read_msh(again, "fuzz-rewritten")), ".msh read back differs from what was written");
  } catch (const Error& e) {
    fuzz::fail("the .msh written does not read back", e.what());
  }
  std::vector<std::array<int, 4>> tets;
  if (const MshElements* b = msh.find(4))
    for (int i = 0; i < b->size(); ++i) tets.push_back({b->element(i)[0], b->element(i)[1], b->element(i)[2], b->element(i)[3]});
  fuzz::check_built_mesh([&] { return tet_mesh_from_msh(msh, "fuzz").mesh; }, msh.points, tets);
  return 0;
}
