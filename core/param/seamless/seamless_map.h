// The seamless map of a field on a whole tet mesh (thesis 7.5.1), end to end: the rows
// (seamless_system.h), the integrable Jacobian optimisation (integrable_jacobians.h), the
// integration to per-corner coordinates with the translations of every interior face
// (map_integration.h), and the validity of the map read back from its coordinates
// (map_validity.h). The map is built and checked also when the optimisation does not reach
// integrability; it is then not conforming, and the validity says where.
#pragma once
#include <string>

#include "core/param/seamless/integrable_jacobians.h"
#include "core/param/seamless/map_integration.h"
#include "core/param/seamless/map_validity.h"

namespace hexable {

struct SeamlessMapOptions {
  IntegrableOptions optimisation;
  MapValidityOptions validity;
};

struct TranslationSummary {
  int faces = 0, tree_faces = 0;
  int nonzero = 0;        // faces whose translation exceeds the conformity tolerance
  double max_norm = 0;
};

struct SeamlessMap {
  SeamlessSystem system;
  IntegrableResult optimisation;
  ParamMap map;
  std::vector<FaceTransition> transitions;
  TranslationSummary translations;
  MapValidity validity;
  int cut_faces = 0;      // interior faces left cut by cut_space.h
  std::string unmet;      // the group with the largest residual when not integrable, by name
};

SeamlessMap seamless_map(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types,
                         const SeamlessMapOptions& o = {}, const IntegrableProgress& progress = {});

}  // namespace hexable
