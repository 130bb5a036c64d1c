// An exhaustive certificate for chart merging (thesis 5.1.2-5.1.3): on small inputs, every
// assignment of the matchings is enumerated against eqs. 5.6-5.9 directly, and the answer
// (a solution exists or not) is compared with determine_matchings. The enumeration shares no
// code with core/merge/: it reads the problem's data (mesh, edge indices, node elements with their
// dual paths and sector angles) and uses core/group and the mesh's fans only.
//  - Alignment (5.1.2) is derived here from the mesh: a tetrahedron's chart fixes u if one of its
//    edges is singular, v if one of its faces is on the boundary.
//  - Gauge (Observation 1): changing the chart of tetrahedron t by g in its stabiliser G_t (the
//    rotations fixing its aligned axes) keeps every constraint. Along a breadth-first spanning
//    tree of the dual graph, the matching into each child is therefore taken from one
//    representative per coset G_child * R (1 value for a free tetrahedron, 6 with one aligned
//    axis, 24 with two); the other matchings take all 24 values. Every solution has a gauge
//    image in this space, so its enumeration decides feasibility.
//  - Constraints: C2 on faces inside a singular fan, eq. 5.6 around every edge (a boundary
//    edge's open fan: rot(u, 2 pi S(e)) if singular, a rotation about v if regular), 5.7 tangent
//    continuity (outgoing axes opposite), 5.8 corners (outgoing axes right-handed), 5.9 sectors
//    (normals continue, the first outgoing axis is the second turned by -k quarter turns about v);
//    other node kinds by their prescribed directions (one rotation maps them to the transported
//    axes). A constraint is tested as soon as its last matching is set, so the enumeration skips
//    only assignments that already violate it.
// Cases: hex-induced problems (feasible) of grids and edge fans in seeded numberings
// (renumber.h), each also with one sector's angle changed at a time (as merge_infeasible_sectors
// makes graphs without a field: eq. 2.3 still holds); both answers must agree on every case and
// each answer must be seen often enough. The enumeration is exponential: a case past its budget
// (in both orders) is counted, not compared. Corner constraints (5.8) belong to interior nodes:
// a tetrahedron split into 4 hexahedra (96 tetrahedra) has one, and each of its corners is also
// tried with the other handedness (a floor on those both answers call infeasible).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/group/octahedral.h"
#include "core/merge/inputs/from_hex.h"
#include "core/merge/problem/renumber.h"
#include "core/merge/solver/chart_merging.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/tet_split.h"
#include "core/mesh/tet_mesh.h"
#include "core/util/random.h"
#include "proofs/harness/claim.h"

namespace {

using hexable::Dir;
using hexable::MergeProblem;
using hexable::Oct;
using hexable::TetMesh;

constexpr Dir kU = Dir::PosX, kV = Dir::PosY;  // the canonical axes of 5.1.2

Dir negate(Dir d) { return hexable::make_dir(hexable::dir_axis(d), -hexable::dir_sign(d)); }

std::array<int, 3> vec(Dir d) {
  std::array<int, 3> a{0, 0, 0};
  a[hexable::dir_axis(d)] = hexable::dir_sign(d);
  return a;
}

// +u if the edge from `centre` to `far` runs with its orientation (edges[e][0] -> edges[e][1]).
Dir outgoing(int centre, int far) { return centre < far ? kU : negate(kU); }

struct Check {
  enum Kind { face_axis, holonomy, node } kind;
  int element;  // a half-face, an edge or a node index
};

class BruteForce {
 public:
  // `greedy`: the variables in an order that closes constraints early; else breadth-first (the
  // order the tree was grown in). Either order enumerates the same space.
  BruteForce(const MergeProblem& p, bool greedy) : p_(p), m_(p.mesh) {
    align();
    make_variables();
    collect_checks();
    order_checks(greedy);
  }
  // log_24 of the assignments in the gauge-fixed space.
  double free_matchings() const {
    double s = 0;
    for (const auto& d : domain_) s += std::log(static_cast<double>(d.size())) / std::log(24.0);
    return s;
  }
  // Whether some assignment satisfies every constraint; nullopt past `budget` visited assignments.
  std::optional<bool> feasible(long budget) {
    matching_.assign(m_.num_half_faces(), Oct::identity());
    budget_ = budget;
    visited_ = 0;
    for (const Check& c : closing_[0])
      if (!holds(c)) return false;
    const bool found = descend(0);
    if (visited_ > budget_) return std::nullopt;
    return found;
  }
  long visited() const { return visited_; }
  // Whether given matchings (one per half-face: a known solution, the solver's answer) are
  // inverse across every interior face and meet every constraint.
  bool satisfied(const std::vector<Oct>& matching) {
    if (static_cast<int>(matching.size()) != m_.num_half_faces()) return false;
    for (int h = 0; h < m_.num_half_faces(); ++h)
      if (m_.opposite[h] >= 0 && matching[m_.opposite[h]] != matching[h].inverse()) return false;
    matching_ = matching;
    for (const auto& list : closing_)
      for (const Check& c : list)
        if (!holds(c)) return false;
    return true;
  }

 private:
  // Per tetrahedron, the mask of its aligned axes: bit 0 u, bit 1 v.
  void align() {
    aligned_.assign(m_.num_tets(), 0);
    singular_.assign(m_.num_tets(), -1);
    for (int t = 0; t < m_.num_tets(); ++t) {
      for (int k = 0; k < 6; ++k)
        if (p_.index4[m_.tet_edges[t][k]] != 0) {
          aligned_[t] |= 1;
          singular_[t] = m_.tet_edges[t][k];
        }
      for (int i = 0; i < 4; ++i)
        if (m_.opposite[4 * t + i] < 0) aligned_[t] |= 2;
    }
  }
  bool fixes(Oct g, int t) const {
    return (!(aligned_[t] & 1) || g.apply(kU) == kU) && (!(aligned_[t] & 2) || g.apply(kV) == kV);
  }
  // One value per coset G_t * r: the smallest id of each.
  std::vector<Oct> coset_representatives(int t) const {
    std::vector<Oct> out;
    for (int r = 0; r < Oct::order; ++r) {
      bool smallest = true;
      for (int g = 0; g < Oct::order && smallest; ++g)
        if (fixes(Oct::from_id(g), t) && (Oct::from_id(g) * Oct::from_id(r)).id() < r) smallest = false;
      if (smallest) out.push_back(Oct::from_id(r));
    }
    return out;
  }
  // Variables: one matching per interior face (its opposite is the inverse). A breadth-first
  // spanning forest of the dual graph picks the tree faces, which take coset representatives of
  // the child's stabiliser (directed parent -> child); the others take all 24 values.
  void make_variables() {
    var_of_.assign(m_.num_half_faces(), -1);
    std::vector<char> seen(m_.num_tets(), 0);
    std::vector<int> queue;
    for (int root = 0; root < m_.num_tets(); ++root) {
      if (seen[root]) continue;
      seen[root] = 1;
      queue.push_back(root);
      for (std::size_t q = queue.size() - 1; q < queue.size(); ++q) {
        const int t = queue[q];
        for (int i = 0; i < 4; ++i) {
          const int h = 4 * t + i, o = m_.opposite[h];
          if (o < 0 || var_of_[h] >= 0) continue;
          var_of_[h] = var_of_[o] = static_cast<int>(var_h_.size());
          var_h_.push_back(h);
          if (!seen[o / 4]) {
            seen[o / 4] = 1;
            queue.push_back(o / 4);
            domain_.push_back(coset_representatives(o / 4));
          } else {
            std::vector<Oct> all;
            for (int g = 0; g < Oct::order; ++g) all.push_back(Oct::from_id(g));
            domain_.push_back(all);
          }
        }
      }
    }
  }
  // Every constraint with the variables it reads.
  void collect_checks() {
    auto add = [&](Check c, const std::vector<int>& half_faces) {
      std::vector<int> vars;
      for (int h : half_faces)
        if (std::find(vars.begin(), vars.end(), var_of_[h]) == vars.end()) vars.push_back(var_of_[h]);
      checks_.push_back({c, vars});
    };
    for (int h = 0; h < m_.num_half_faces(); ++h) {
      const int o = m_.opposite[h];
      if (o >= 0 && singular_[h / 4] >= 0 && singular_[h / 4] == singular_[o / 4]) add({Check::face_axis, h}, {h});
    }
    for (int e = 0; e < m_.num_edges(); ++e) {
      const hexable::EdgeFan fan = hexable::edge_fan(m_, e);
      add({Check::holonomy, e}, std::vector<int>(fan.exits.begin(), fan.exits.end() - (m_.edge_boundary[e] ? 1 : 0)));
    }
    for (std::size_t n = 0; n < p_.nodes.size(); ++n) {
      std::vector<int> hs;
      for (const auto& el : p_.nodes[n].elements) hs.insert(hs.end(), el.path.begin(), el.path.end());
      add({Check::node, static_cast<int>(n)}, hs);
    }
  }
  // The order of the variables (greedy: the next variable closes the most constraints, then leaves
  // the most with one variable open, then has the fewest values), and each constraint is tested when its last variable is set (list 0: before any).
  void order_checks(bool greedy) {
    const int nv = static_cast<int>(var_h_.size());
    std::vector<std::vector<int>> of_var(nv);
    std::vector<int> open(checks_.size());
    for (std::size_t c = 0; c < checks_.size(); ++c) {
      open[c] = static_cast<int>(checks_[c].second.size());
      for (int x : checks_[c].second) of_var[x].push_back(static_cast<int>(c));
    }
    std::vector<int> pos(nv, -1);
    for (int k = 0; k < nv; ++k) {
      if (!greedy) {
        pos[k] = k;
        order_.push_back(k);
        continue;
      }
      long best_score = -1;
      int best = -1;
      for (int x = 0; x < nv; ++x) {
        if (pos[x] >= 0) continue;
        long closes = 0, nearly = 0;
        for (int c : of_var[x]) closes += open[c] == 1, nearly += open[c] == 2;
        const long score = (closes * 1000 + nearly) * 100 + (24 - static_cast<long>(domain_[x].size()));
        if (score > best_score) best_score = score, best = x;
      }
      pos[best] = k;
      order_.push_back(best);
      for (int c : of_var[best]) --open[c];
    }
    closing_.assign(nv + 1, {});
    for (const auto& [c, vars] : checks_) {
      int last = -1;
      for (int x : vars) last = std::max(last, pos[x]);
      closing_[last + 1].push_back(c);
    }
  }
  bool descend(int depth) {
    if (depth == static_cast<int>(var_h_.size())) return true;
    const int x = order_[depth], h = var_h_[x], o = m_.opposite[h];
    for (Oct r : domain_[x]) {
      if (++visited_ > budget_) return false;
      matching_[h] = r;
      matching_[o] = r.inverse();
      bool ok = true;
      for (const Check& c : closing_[depth + 1])
        if (!(ok = holds(c))) break;
      if (ok && descend(depth + 1)) return true;
    }
    return false;
  }
  Oct transport(const std::vector<int>& path) const {
    Oct r = Oct::identity();
    for (int h : path) r = matching_[h] * r;
    return r;
  }
  bool holds(const Check& c) const {
    switch (c.kind) {
      case Check::face_axis:
        return matching_[c.element].apply(kU) == kU;
      case Check::holonomy:
        return holonomy_holds(c.element);
      case Check::node:
        return node_holds(p_.nodes[c.element]);
    }
    return false;
  }
  // Eq. 5.6 (and 5.2 for boundary edges in the canonical coordinates).
  bool holonomy_holds(int e) const {
    const hexable::EdgeFan fan = hexable::edge_fan(m_, e);
    const int steps = fan.size() - (m_.edge_boundary[e] ? 1 : 0);
    Oct r = Oct::identity();
    for (int k = 0; k < steps; ++k) r = matching_[fan.exits[k]] * r;
    const int q = p_.index4[e];
    if (q != 0) return r == Oct::rot(hexable::dir_axis(kU), q);
    return m_.edge_boundary[e] ? r.apply(kV) == kV : r == Oct::identity();
  }
  bool node_holds(const hexable::NodeConstraint& c) const {
    using hexable::NodeKind;
    std::vector<Dir> moved;
    for (const auto& el : c.elements) moved.push_back(transport(el.path).apply(el.axis));
    const auto edge_axis = [&](std::size_t i) { return transport(c.elements[i].path).apply(outgoing(c.centre, c.far[i])); };
    switch (c.kind) {
      case NodeKind::tangent:  // eq. 5.7
        return edge_axis(0) == negate(edge_axis(1));
      case NodeKind::corner: {  // eq. 5.8
        const auto a = vec(edge_axis(0)), b = vec(edge_axis(1)), z = vec(edge_axis(2));
        return std::array<int, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]} == z;
      }
      case NodeKind::sector: {  // eq. 5.9: elements 0, 1 the first edge and normal, 2, 3 the second
        const Oct r0 = transport(c.elements[0].path), r1 = transport(c.elements[2].path);
        return r0.apply(kV) == r1.apply(kV) &&
               r0.apply(outgoing(c.centre, c.far[0])) ==
                   r1.apply(Oct::rot(hexable::dir_axis(kV), -c.sector_quarters).apply(outgoing(c.centre, c.far[1])));
      }
      default:
        for (int g = 0; g < Oct::order; ++g) {
          bool all = true;
          for (std::size_t i = 0; all && i < moved.size(); ++i) all = Oct::from_id(g).apply(c.elements[i].target) == moved[i];
          if (all) return true;
        }
        return false;
    }
  }

  const MergeProblem& p_;
  const TetMesh& m_;
  std::vector<int> aligned_, singular_;
  std::vector<int> var_of_, var_h_, order_;
  std::vector<std::pair<Check, std::vector<int>>> checks_;
  std::vector<std::vector<Oct>> domain_;
  std::vector<std::vector<Check>> closing_;
  std::vector<Oct> matching_;
  long budget_ = 0, visited_ = 0;
};

struct Base {
  std::string name;
  hexable::HexMergeInput input;
  int numberings;      // the input as built and in numberings-1 seeded others
  int sector_odds;     // each other angle of each sector is tried with probability 1/sector_odds
};

// One tetrahedron split into 4 hexahedra: its centre is an interior node with 4 valence-3 edges,
// any 3 of which are the edges of one hexahedron's corner (two corner constraints, eq. 5.8), in
// 96 tetrahedra -- the smallest hex-induced input with corners found.
hexable::HexMesh split_tetrahedron() {
  return hexable::split_tets_into_hexes({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{{0, 1, 2, 3}}});
}

std::vector<Base> bases() {
  using namespace hexable;
  return {{"1x1x1 grid", merge_problem_from_hex(structured_grid(1, 1, 1)), 40, 6},
          {"2x1x1 grid", merge_problem_from_hex(structured_grid(2, 1, 1)), 10, 4},
          {"valence-3 edge fan", merge_problem_from_hex(hex_edge_fan(3, 1)), 6, 4},
          {"valence-4 edge fan", merge_problem_from_hex(hex_edge_fan(4, 1)), 8, 4},
          {"two-layer valence-3 edge fan", merge_problem_from_hex(hex_edge_fan(3, 2)), 3, 8},
          {"tetrahedron split into 4 hexahedra", merge_problem_from_hex(split_tetrahedron()), 8, 8}};
}

struct Case {
  MergeProblem problem;
  std::string name;
  bool corner_swapped = false;
};

// The problem as given, then with each corner of the other handedness (its first two edges
// swapped, targets kept: [d1, d0, d2] -> [+x, +y, +z]; the enumeration reads the order, the
// solver the targets), then with each other angle of some of its sectors (eq. 5.9).
std::vector<Case> variants(const MergeProblem& p, const std::string& name, const Base& b, hexable::Rng& rng) {
  using namespace hexable;
  std::vector<Case> cases{{p, name}};
  for (std::size_t c = 0; c < p.nodes.size(); ++c) {
    if (p.nodes[c].kind != NodeKind::corner) continue;
    MergeProblem q = p;
    NodeConstraint& n = q.nodes[c];
    std::swap(n.far[0], n.far[1]);
    std::swap(n.elements[0], n.elements[1]);
    std::swap(n.elements[0].target, n.elements[1].target);
    cases.push_back({std::move(q), name + ", corner " + std::to_string(c) + " at " + vert_name(p.nodes[c].centre) + " swapped", true});
  }
  for (std::size_t c = 0; c < p.nodes.size(); ++c) {
    const NodeConstraint& n = p.nodes[c];
    if (n.kind != NodeKind::sector) continue;
    for (int quarters = 1; quarters <= 3; ++quarters) {
      if (quarters == n.sector_quarters || rng.below(b.sector_odds) != 0) continue;
      MergeProblem q = p;
      // Canonical sector targets (docs/formats.md, libSCOF): d0 = rot(normal, -k) (+x).
      q.nodes[c].sector_quarters = quarters;
      q.nodes[c].elements[0].target = Oct::rot(2, -quarters).apply(Dir::PosX);
      cases.push_back({std::move(q), name + ", sector at " + vert_name(n.centre) + " of " + std::to_string(90 * quarters) + " degrees"});
    }
  }
  return cases;
}

}  // namespace

HEXABLE_CLAIM(merge_brute_force,
              "On small chart-merging inputs (hex-induced, with one corner of the other handedness, with one sector angle changed), an exhaustive enumeration of the matchings up to "
              "gauge against eqs. 5.6-5.9, sharing no code with the solver, agrees with determine_matchings on whether a field exists",
              "thesis 5.1.2 (eqs. 5.6-5.9, Observation 1), 5.1.3", true) {
  using namespace hexable;
  constexpr long kBudget = 2'000'000;  // visited assignments per order
  Rng rng(ctx.seed);
  long feasible = 0, infeasible = 0, undecided = 0, visited = 0, swapped[2] = {0, 0};
  double widest = 0;
  for (const Base& b : bases()) {
    BruteForce own(b.input.problem, false);
    v.check(own.satisfied(b.input.reference), b.name + ": the hex matchings violate the enumeration's constraints");
    for (int k = 0; k < b.numberings; ++k) {
      const std::uint64_t seed = rng.next();
      for (const Case& c : variants(k == 0 ? b.input.problem : renumber(b.input.problem, seed),
                                    b.name + (k == 0 ? "" : ", numbering " + std::to_string(seed)), b, rng)) {
        std::optional<bool> exists;
        for (bool greedy : {false, true}) {
          BruteForce brute(c.problem, greedy);
          widest = std::max(widest, brute.free_matchings());
          exists = brute.feasible(kBudget);
          visited += brute.visited();
          if (exists) break;
        }
        if (!exists) {
          ++undecided;
          continue;
        }
        const MergeResult r = determine_matchings(c.problem);
        if (!v.check(r.status != MergeStatus::search_limit, c.name + ": the solver hit its limit")) continue;
        v.check((r.status == MergeStatus::feasible) == *exists,
                c.name + ": solver " + merge_status_name(r.status) + ", enumeration " + (*exists ? "feasible" : "infeasible"));
        if (r.status == MergeStatus::feasible)
          v.check(BruteForce(c.problem, false).satisfied(r.matching), c.name + ": the solver's matchings violate eqs. 5.6-5.9");
        ++(*exists ? feasible : infeasible);
        if (c.corner_swapped) ++swapped[*exists];
      }
    }
  }
  v.note(std::to_string(visited) + " assignments visited, at most 24^" + std::to_string(widest).substr(0, 5) +
         " in one gauge-fixed space; " + std::to_string(undecided) + " cases past the enumeration budget");
  v.note("corners of the other handedness: " + std::to_string(swapped[1]) + " feasible, " + std::to_string(swapped[0]) + " infeasible");
  v.floor(feasible, 60, "feasible cases, both answers");
  v.floor(infeasible, 600, "infeasible cases, both answers");
  v.floor(swapped[0], 8, "infeasible cases with a corner of the other handedness, both answers");
}
