// Eq. 2.3 is necessary, not sufficient (thesis 5.1.3, "Relation to Global Necessary
// Condition"): chart merging must answer INFEASIBLE for graphs that pass it but admit no field.
// Cases: the hex-induced problems of small grids (feasible, eq. 2.3 = 0) with one boundary sector
// of one node prescribed at another of 90, 180, 270 degrees than its own. Edge indices and node
// valences -- all that eq. 2.3 sees -- are those of the hex mesh, so eq. 2.3 still holds; but the
// sector angles at a node sum to the angle the boundary field turns around it (eq. 5.5), so no
// matchings exist. The search must prove it (status infeasible, not search_limit) and name the
// constraints it could not meet. The inconsistency is global (the cube's corners fix each other),
// so the conflict may surface at another node's edge; how often it names the changed node or one
// of its edges is reported.
#include <array>
#include <string>

#include "core/merge/solver/chart_merging.h"
#include "core/merge/inputs/from_hex.h"
#include "core/merge/io/libscof.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/tet_mesh.h"
#include "proofs/harness/claim.h"

namespace {

bool located_at(const hexable::MergeProblem& p, const std::vector<hexable::Violation>& unmet, int v) {
  const hexable::TetMesh& m = p.mesh;
  for (const hexable::Violation& u : unmet) {
    if (u.kind == hexable::ViolationKind::node && p.nodes[u.element].kind == hexable::NodeKind::sector &&
        p.nodes[u.element].centre == v)
      return true;
    if (u.kind == hexable::ViolationKind::edge_holonomy && (m.edges[u.element][0] == v || m.edges[u.element][1] == v))
      return true;
  }
  return false;
}

}  // namespace

HEXABLE_CLAIM(merge_infeasible_sectors,
              "A graph with the edge indices of a hex mesh (eq. 2.3 holds) but one node's sector angle "
              "changed (90, 180 or 270 degrees) has no compatible field: chart merging proves INFEASIBLE and names the unmet constraints",
              "thesis 5.1.3 (relation to eq. 2.3), eq. 5.5", false) {
  using namespace hexable;
  long cases = 0, branches = 0, at_node = 0;
  for (const auto& [nx, ny, nz] : {std::array<int, 3>{1, 1, 1}, std::array<int, 3>{2, 1, 1}}) {
    const HexMergeInput base = merge_problem_from_hex(structured_grid(nx, ny, nz));
    const std::string grid = std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz) + " grid";
    for (std::size_t c = 0; c < base.problem.nodes.size(); ++c) {
      if (base.problem.nodes[c].kind != NodeKind::sector) continue;
      for (int quarters : {1, 2, 3}) {
        if (quarters == base.problem.nodes[c].sector_quarters) continue;
        MergeProblem p = base.problem;
        NodeConstraint& s = p.nodes[c];
        // Canonical sector targets (docs/formats.md, libSCOF): d0 = rot(normal, -k) (+x).
        s.sector_quarters = quarters;
        s.elements[0].target = Oct::rot(2, -quarters).apply(Dir::PosX);
        const std::string name = grid + ", sector " + std::to_string(c) + " at " + vert_name(s.centre) + " set to " +
                                 std::to_string(90 * quarters) + " degrees";
        if (!v.check(!check_matchings(p, base.reference).empty(), name + ": the hex matchings still satisfy it"))
          continue;
        // Solved as written and read back (`merge --write-libscof`, then `merge` on the file).
        const MergeProblem back = read_libscof_text(write_libscof(p), name + ".ovm");
        const MergeResult r = determine_matchings(back);
        ++cases;
        branches += r.branches;
        if (!v.check(r.status == MergeStatus::infeasible, name + ": " + merge_status_name(r.status))) continue;
        if (!v.check(!r.unmet.empty(), name + ": no unmet constraint named")) continue;
        at_node += located_at(back, r.unmet, s.centre);
      }
    }
  }
  // The 1x1x1 grid alone has 24 sectors with two other angles each.
  constexpr long kMinCases = 48;
  v.check(cases >= kMinCases, std::to_string(cases) + " altered inputs solved, fewer than " + std::to_string(kMinCases));
  v.note(std::to_string(cases) + " altered inputs, all INFEASIBLE with the unmet constraints named; " +
         std::to_string(branches) + " branch points in total");
  v.note(std::to_string(at_node) + " of them name the changed node or one of its edges, the others a constraint "
         "elsewhere on the same cycle of corners");
}
