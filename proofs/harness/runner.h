// Runs claims and reports them: a table for people, JSON for machines (`hexable verify`).
#pragma once
#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "proofs/harness/claim.h"

namespace hexable::proofs {

struct ClaimRun {
  const Claim* claim;
  Verdict verdict;
  double seconds = 0;
  std::string error;  // an exception escaped the claim: counts as a failure
  bool passed() const { return error.empty() && verdict.passed(); }
};

// Runs the claims in order; writes one progress line per claim to `progress` as it finishes
// (with its notes and failures when `detailed`).
std::vector<ClaimRun> run_claims(const std::vector<const Claim*>& claims, const ClaimContext& ctx,
                                 std::ostream& progress, bool detailed);

void print_table(const std::vector<ClaimRun>& runs, std::ostream& out);
nlohmann::json report_json(const std::vector<ClaimRun>& runs, const ClaimContext& ctx);

}  // namespace hexable::proofs
