// Fuzz target: the libSCOF reader (core/merge/io/libscof.h) on arbitrary bytes. Either it throws
// hexable::Error, or writing the problem and reading it back gives every point, tetrahedron,
// edge index and node constraint (kind, centre, far ends, common tetrahedron, sector angle, and
// each element's tetrahedron, dual path, axis and target) unchanged.
#include <cstdint>
#include <string>

#include "core/merge/io/libscof.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"

namespace {

bool same_element(const hexable::AxisElement& a, const hexable::AxisElement& b) {
  return a.tet == b.tet && a.path == b.path && a.axis == b.axis && a.target == b.target;
}

bool same_node(const hexable::NodeConstraint& a, const hexable::NodeConstraint& b) {
  if (a.kind != b.kind || a.centre != b.centre || a.far != b.far || a.common_tet != b.common_tet ||
      a.sector_quarters != b.sector_quarters || a.elements.size() != b.elements.size())
    return false;
  for (std::size_t i = 0; i < a.elements.size(); ++i)
    if (!same_element(a.elements[i], b.elements[i])) return false;
  return true;
}

bool same_problem(const hexable::MergeProblem& a, const hexable::MergeProblem& b) {
  if (!hexable::fuzz::same_reals(a.mesh.points, b.mesh.points) || a.mesh.tets != b.mesh.tets ||
      a.mesh.edges != b.mesh.edges || a.index4 != b.index4 || a.nodes.size() != b.nodes.size())
    return false;
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    if (!same_node(a.nodes[i], b.nodes[i])) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexable;
  try {
    const MergeProblem p = read_libscof_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    const std::string text = write_libscof(p);
    const MergeProblem q = read_libscof_text(text, "fuzz-rewritten");
    fuzz::require(same_problem(p, q), "libSCOF read back differs from what was written");
    fuzz::require(write_libscof(q) == text, "libSCOF written twice differs");
  } catch (const Error&) {
  }
  return 0;
}
