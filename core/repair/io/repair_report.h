// The typed record of a repair run (correction_driver.h): what each operation did, which
// attempts failed, and one record per step in the order the driver ran them (thesis 7.4.1,
// steps (0)-(5) and Algorithm 5). Names appear only when a report is written (the JSON keys of
// docs/formats.md, "Repair report"); tests and claims read the enums.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

#include "core/repair/check/meshability.h"

namespace hexable {

// Operations done, one count each (docs/repair.md names the step of each).
enum class RepairOp : std::uint8_t {
  tighten,            // step (0): disk twists kept
  collapse,           // step (1): compound edges collapsed
  wedge_split,        // step (1): edges split to put a triangle inside a one-tetrahedron wedge
  split,              // step (1): non-meshable edges split
  polar_wedge,        // step (1): polar sector wedges opened
  feature_polar,      // step (2)
  decompose,          // step (3): arcs detached
  detach_zipper,      // step (3): zipper nodes detached
  boundary_arc,       // step (3): touching arcs and arcs with no partner moved off boundary vertices
  constrained_polar,  // step (4)
  unzip,              // step (5): S2
  zip,                // step (5): S1
  polar_sector,       // step (5): S3
  smoothing_sweeps,   // Algorithm 5: sweeps done
};
inline constexpr std::size_t kRepairOps = 14;

// Attempts that failed with a reason, by the operation tried (step (5) counts a node once,
// after all its strategies failed).
enum class RepairAttempt : std::uint8_t {
  collapse, split, polar_wedge, feature_polar, decompose, boundary_arc, constrained_polar, zipper
};
inline constexpr std::size_t kRepairAttempts = 8;

const char* repair_op_name(RepairOp op);
const char* repair_attempt_name(RepairAttempt a);

// A count per enum value, all present (zero when nothing happened).
template <class Key, std::size_t N>
struct Tally {
  std::array<int, N> n{};
  int& operator[](Key k) { return n[static_cast<std::size_t>(k)]; }
  int operator[](Key k) const { return n[static_cast<std::size_t>(k)]; }
  static constexpr std::size_t size() { return N; }
  static Key key(std::size_t i) { return static_cast<Key>(i); }
};
using OperationCounts = Tally<RepairOp, kRepairOps>;
using FailureCounts = Tally<RepairAttempt, kRepairAttempts>;

enum class RepairStep : std::uint8_t {
  tighten,            // step (0), before the rounds
  edges,              // step (1)
  feature_polar,      // step (2)
  decompose,          // step (3)
  constrained_polar,  // step (4)
  zipper,             // step (5)
  tighten_again,      // step (0) once more after the rounds
  smoothing,          // Algorithm 5
  align,              // 7.4.2: singular vertex relocation and mesh improvement (vertices moved)
};
const char* repair_step_name(RepairStep s);

// One step as run: `round` is 0 outside the rounds; `repaired` the repairs it made (twists for
// step (0), sweeps for Algorithm 5); `left` what it leaves of its own target: step (2)
// feature-feature polar sectors, step (3) non-meshable vertices other than zipper nodes, step (4)
// constrained polar sectors, otherwise non-meshable edges plus vertices; `after` the counts then.
struct StepRecord {
  int round = 0;
  RepairStep step = RepairStep::edges;
  int repaired = 0;
  int left = 0;
  MeshabilityCounts after;
};

}  // namespace hexable
