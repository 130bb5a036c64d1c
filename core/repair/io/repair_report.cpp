#include "core/repair/io/repair_report.h"

namespace hexable {

// The JSON keys of docs/formats.md, "Repair report": renaming one breaks readers of old reports.
const char* repair_op_name(RepairOp op) {
  switch (op) {
    case RepairOp::tighten: return "tighten";
    case RepairOp::collapse: return "collapse";
    case RepairOp::wedge_split: return "wedge_split";
    case RepairOp::split: return "split";
    case RepairOp::polar_wedge: return "polar_wedge";
    case RepairOp::feature_polar: return "feature_polar";
    case RepairOp::decompose: return "decompose";
    case RepairOp::detach_zipper: return "detach_zipper";
    case RepairOp::boundary_arc: return "boundary_arc";
    case RepairOp::constrained_polar: return "constrained_polar";
    case RepairOp::unzip: return "unzip";
    case RepairOp::zip: return "zip";
    case RepairOp::polar_sector: return "polar_sector";
    case RepairOp::smoothing_sweeps: return "smoothing_sweeps";
  }
  return "?";
}

const char* repair_attempt_name(RepairAttempt a) {
  switch (a) {
    case RepairAttempt::collapse: return "collapse";
    case RepairAttempt::split: return "split";
    case RepairAttempt::polar_wedge: return "polar_wedge";
    case RepairAttempt::feature_polar: return "feature_polar";
    case RepairAttempt::decompose: return "decompose";
    case RepairAttempt::boundary_arc: return "boundary_arc";
    case RepairAttempt::constrained_polar: return "constrained_polar";
    case RepairAttempt::zipper: return "zipper";
  }
  return "?";
}

const char* repair_step_name(RepairStep s) {
  switch (s) {
    case RepairStep::tighten: return "step (0)";
    case RepairStep::edges: return "step (1)";
    case RepairStep::feature_polar: return "step (2)";
    case RepairStep::decompose: return "step (3)";
    case RepairStep::constrained_polar: return "step (4)";
    case RepairStep::zipper: return "step (5)";
    case RepairStep::tighten_again: return "step (0) again";
    case RepairStep::smoothing: return "Algorithm 5";
    case RepairStep::align: return "7.4.2 align";
  }
  return "?";
}

}  // namespace hexable
