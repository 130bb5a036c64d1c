// Fuzz target: the libSCOF reader (core/merge/io/libscof.h) on arbitrary bytes. Either it parses, and
// then writing and re-reading keeps the tetrahedra, edge indices and constraint count, or it
// throws hexable::Error; nothing else.
#include <cstdint>
#include <string>

#include "core/merge/io/libscof.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const hexable::MergeProblem p =
        hexable::read_libscof_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    const hexable::MergeProblem q = hexable::read_libscof_text(hexable::write_libscof(p), "fuzz-rewritten");
    if (q.mesh.num_tets() != p.mesh.num_tets() || q.nodes.size() != p.nodes.size()) __builtin_trap();
    int sp = 0, sq = 0;
    for (int x : p.index4) sp += x != 0;
    for (int x : q.index4) sq += x != 0;
    if (sp != sq) __builtin_trap();
  } catch (const hexable::Error&) {
  }
  return 0;
}
