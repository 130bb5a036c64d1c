// The state of the search over faces, undoable: probes and backtracking return to a mark instead
// of copying it (a trail of changed variables; the chart forest undoes its own merges). Per
// variable of the ConstraintSystem: its value (-1 while open), its domain (a mask over the 24
// rotations) and the decisions the domain follows from (decision_levels.h); the charts that the
// determined matchings join (chart_forest.h, 5.1.3). The solver owns it and changes it; the search
// over patches reads it through a const reference.
#pragma once
#include <cstdint>
#include <vector>

#include "core/merge/problem/chart_forest.h"
#include "core/merge/solver/constraint_system.h"
#include "core/merge/solver/decision_levels.h"

namespace hexable::merge_solver {

class SearchState {
 public:
  explicit SearchState(const ConstraintSystem& sys)
      : value_(sys.num_vars(), -1), domain_(sys.num_vars()), why_(sys.num_vars()), charts_(sys.problem) {
    for (int v = 0; v < sys.num_vars(); ++v) domain_[v] = face_allowed(sys.problem, sys.var_h[v]);
  }

  int value(int v) const { return value_[v]; }
  bool open(int v) const { return value_[v] < 0; }
  std::uint32_t domain(int v) const { return domain_[v]; }
  const DecisionLevels& why(int v) const { return why_[v]; }
  const ChartForest& charts() const { return charts_; }
  long assigned() const { return assigned_; }  // variables with a value

  struct Mark {
    std::size_t changes, charts;
  };
  Mark mark() const { return {trail_.size(), charts_.mark()}; }
  void undo(const Mark& m) {
    for (; trail_.size() > m.changes; trail_.pop_back()) {
      const Change& c = trail_.back();
      if (c.value < 0 && value_[c.var] >= 0) --assigned_;
      value_[c.var] = c.value;
      domain_[c.var] = c.domain;
      why_[c.var] = c.why;
    }
    charts_.undo(m.charts);
  }
  // The variables changed since `m`, in order (repeats included).
  template <class F>
  void for_each_change_since(const Mark& m, F&& f) const {
    for (std::size_t k = m.changes; k < trail_.size(); ++k) f(trail_[k].var);
  }

  // Sets v to `id`, which follows from the decisions `why`.
  void assign(int v, int id, const DecisionLevels& why) {
    save(v);
    value_[v] = static_cast<std::int8_t>(id);
    domain_[v] = 1u << id;
    why_[v] = why;
    ++assigned_;
  }
  // Narrows v's domain to `d`, adding `why` to its reasons.
  void narrow(int v, std::uint32_t d, const DecisionLevels& why) {
    save(v);
    domain_[v] = d;
    why_[v] |= why;
  }
  // Joins the charts of tetrahedra i and j by the matching r (trailed by the chart forest).
  void join_charts(int i, int j, Oct r) { charts_.assign(i, j, r); }

 private:
  struct Change {
    int var;
    std::int8_t value;
    std::uint32_t domain;
    DecisionLevels why;
  };
  void save(int v) { trail_.push_back({v, value_[v], domain_[v], why_[v]}); }

  std::vector<std::int8_t> value_;
  std::vector<std::uint32_t> domain_;
  std::vector<DecisionLevels> why_;
  ChartForest charts_;
  long assigned_ = 0;
  std::vector<Change> trail_;
};

}  // namespace hexable::merge_solver
