#include "core/param/seamless/seamless_map.h"

namespace hexable {

SeamlessMap seamless_map(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types,
                         const SeamlessMapOptions& o, const IntegrableProgress& progress) {
  SeamlessMap s;
  s.system = build_seamless_system(m, f);
  const CutSpace cut = cut_space(m, f);
  s.cut_faces = cut.cut_faces;
  s.optimisation = optimise_jacobians(s.system, cut, o.optimisation, progress);
  const std::vector<int>& flat = s.optimisation.flat_tets;
  if (!flat.empty()) {
    s.unmet = "injectivity: the alignment forces " + tet_name(flat.front()) + " flat (" + std::to_string(flat.size()) +
              " tetrahedra; no aligned map is locally injective, the continuation was not run)";
  } else if (s.optimisation.worst_group >= 0) {
    const StarConstraintGroup& g = s.system.groups[s.optimisation.worst_group];
    s.unmet = std::string(star_constraint_name(g.kind)) + " of " +
              (g.kind == StarConstraint::feature_curve ? edge_name(g.element) : half_face_name(g.element));
  }
  s.map = integrate_map(m, f, s.optimisation.x);
  s.transitions = face_transitions(m, f, s.map);
  s.validity = check_map(m, types, s.map, s.transitions, o.validity);
  TranslationSummary& t = s.translations;
  for (const FaceTransition& ft : s.transitions) {
    ++t.faces;
    t.tree_faces += s.map.tree_face[ft.half_face] != 0;
    const double n = ft.t.norm();
    t.nonzero += n > s.validity.tolerance;
    t.max_norm = std::max(t.max_norm, n);
  }
  return s;
}

}  // namespace hexable
