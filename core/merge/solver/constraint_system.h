// The unknowns and constraints of DetermineMatchings (thesis 5.1.2-5.1.3) in the form both searches
// read. A variable is an interior face: its value is the matching of one of its half-faces (the
// other's is the inverse). A constraint is a product of matchings along a list of half-faces, its
// steps: the fan of every edge (eq. 5.6), the boundary vertex cycles (Algorithm 3,
// boundary_cycles.h) and the dual paths of the node constraints (eqs. 5.7-5.9, in that order).
// Built once per attempt, read-only afterwards.
#pragma once
#include <cstdint>
#include <vector>

#include "core/merge/problem/boundary_cycles.h"
#include "core/merge/problem/merge_problem.h"

namespace hexable::merge_solver {

inline constexpr std::uint32_t kAll = (1u << 24) - 1;  // every value of a matching (a mask over Oct)

struct ConstraintSystem {
  explicit ConstraintSystem(const MergeProblem& p);

  const MergeProblem& problem;
  const TetMesh& mesh;
  std::vector<int> var_of;  // per half-face: its face's variable, -1 on the boundary
  std::vector<int> var_h;   // per variable: the half-face whose matching is its value
  // Constraint c < mesh.num_edges() is the fan of edge c, c < first_node a boundary vertex cycle
  // (cycles[c - num_edges]), the others node constraint c - first_node; steps con_off[c] to
  // con_off[c + 1].
  std::vector<int> con_off, steps;
  std::vector<int> step_var;    // per step: the variable of its half-face, or -1
  std::vector<char> step_fwd;   // per step: the variable's value is the step's matching (not its inverse)
  std::vector<std::uint32_t> allowed;  // per fan or cycle: the values its product may take
  std::vector<int> var_con_off, var_cons;  // per variable: the constraints it occurs in, each once
  std::vector<BoundaryCycle> cycles;
  int first_node = 0;       // the fans and cycles before it
  int num_constraints = 0;  // fans, cycles and node constraints; learned nogoods come after

  int num_vars() const { return static_cast<int>(var_h.size()); }
  const NodeConstraint& node(int c) const { return problem.nodes[c - first_node]; }
  // The matching across half-face h when its face's variable has value `value`.
  Oct matching(int h, int value) const {
    const Oct r = Oct::from_id(value);
    return var_h[var_of[h]] == h ? r : r.inverse();
  }
  // The matching at step st when its variable has value `value`.
  Oct step_matching(int st, int value) const {
    const Oct r = Oct::from_id(value);
    return step_fwd[st] ? r : r.inverse();
  }
};

}  // namespace hexable::merge_solver
