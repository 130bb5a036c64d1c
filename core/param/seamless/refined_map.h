// The seamless map of a field on its mesh and, when that map is not valid, on red refinements of
// the mesh carrying the same field (thesis 7.4.3: "the final tet mesh needs further refinement"
// as the input to the parametrization). Refinement keeps the field's topology exactly: each new
// tetrahedron has the frame of the old one it lies in, faces inside an old tetrahedron the
// identity, the quarters of an old face its matching, so every old edge's halves have its type,
// every new edge is regular and the singularity graph is the same with its arcs subdivided
// (tests check it). What it adds is room: a piecewise-linear map that must be injective,
// integrable and aligned on a coarse mesh can have no solution where the same field on a finer
// mesh has one (the shared HexMe s06c_dodecahedron after `repair --method full`:
// docs/seamless_map.md).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/field/edge_type.h"
#include "core/param/seamless/seamless_map.h"

namespace hexable {

struct RefinementOptions {
  int max_refinements = 0;   // rounds of refine_tets() at most (0: the mesh as given only)
  int max_tets = 200000;     // no round whose mesh would have more tetrahedra than this
};

struct MapAttempt {
  int tetrahedra = 0;
  bool valid = false;
  double seconds = 0;
  std::string failure;  // MapValidity::failure (empty when valid), or why it was not computed
};

struct RefinedMap {
  TetMesh mesh;                  // the mesh of the last attempt
  OctField field;                // the field on it
  std::vector<EdgeType> types;   // its edge types
  SeamlessMap map;               // the last attempt's map
  int refinements = 0;           // rounds made
  std::vector<MapAttempt> attempts;
};

// Called before each refined attempt with the attempt that was not valid and the tetrahedra of
// the next mesh (progress reports).
using RefineProgress = std::function<void(const MapAttempt& last, int next_tetrahedra)>;

// seamless_map() on m, then while the map is not valid, rounds are left and the refined mesh
// stays within max_tets, on refine_tets() of the last mesh with the field carried. A refined
// attempt that throws hexable::Error (CHOLMOD out of memory) is listed, with "not computed: "
// and the error as its failure, and ends the rounds: the result is the last map computed.
RefinedMap refined_seamless_map(const TetMesh& m, const OctField& f, const RefinementOptions& r,
                                const SeamlessMapOptions& o = {}, const IntegrableProgress& progress = {},
                                const RefineProgress& on_refine = {});

}  // namespace hexable
