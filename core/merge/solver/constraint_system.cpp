#include "core/merge/solver/constraint_system.h"

#include "core/util/error.h"

namespace hexable::merge_solver {

ConstraintSystem::ConstraintSystem(const MergeProblem& p) : problem(p), mesh(p.mesh) {
  for (const NodeConstraint& c : p.nodes)
    if (c.elements.size() > 16) throw Error("node constraint at " + vert_name(c.centre) + " has more than 16 elements");
  var_of.assign(mesh.num_half_faces(), -1);
  for (int h = 0; h < mesh.num_half_faces(); ++h)
    if (mesh.opposite[h] > h) {
      var_of[h] = var_of[mesh.opposite[h]] = static_cast<int>(var_h.size());
      var_h.push_back(h);
    }
  const int nv = num_vars();
  const int ne = mesh.num_edges();
  con_off.push_back(0);
  for (int e = 0; e < ne; ++e) {
    const EdgeFan fan = edge_fan(mesh, e);
    for (int k = 0; k < (mesh.edge_boundary[e] ? fan.size() - 1 : fan.size()); ++k) steps.push_back(fan.exits[k]);
    con_off.push_back(static_cast<int>(steps.size()));
    allowed.push_back(edge_allowed(p, e));
  }
  cycles = boundary_vertex_cycles(p);
  for (const BoundaryCycle& c : cycles) {
    steps.insert(steps.end(), c.steps.begin(), c.steps.end());
    con_off.push_back(static_cast<int>(steps.size()));
    allowed.push_back(c.allowed);
  }
  first_node = ne + static_cast<int>(cycles.size());
  for (const NodeConstraint& c : p.nodes) {
    for (const AxisElement& el : c.elements) steps.insert(steps.end(), el.path.begin(), el.path.end());
    con_off.push_back(static_cast<int>(steps.size()));
  }
  num_constraints = static_cast<int>(con_off.size()) - 1;
  // Per variable its constraints: counted in the first pass, filled in the second.
  std::vector<int> count(nv + 1, 0), fill;
  std::vector<int> last(nv, -1);
  for (int pass = 0; pass < 2; ++pass) {
    std::fill(last.begin(), last.end(), -1);
    for (int c = 0; c < num_constraints; ++c)
      for (int s = con_off[c]; s < con_off[c + 1]; ++s) {
        const int v = var_of[steps[s]];
        if (v < 0 || last[v] == c) continue;
        last[v] = c;
        if (pass == 0) ++count[v + 1];
        else var_cons[fill[v]++] = c;
      }
    if (pass == 0) {
      for (int v = 0; v < nv; ++v) count[v + 1] += count[v];
      var_con_off = count;
      var_cons.resize(count[nv]);
      fill.assign(count.begin(), count.end() - 1);
    }
  }
  step_var.resize(steps.size());
  step_fwd.resize(steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    step_var[k] = var_of[steps[k]];
    step_fwd[k] = step_var[k] >= 0 && var_h[step_var[k]] == steps[k];
  }
}

}  // namespace hexable::merge_solver
