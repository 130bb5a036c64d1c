#include "proofs/harness/runner.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <nlohmann/json.hpp>
#include <ostream>

namespace hexable::proofs {

std::vector<ClaimRun> run_claims(const std::vector<const Claim*>& claims, const ClaimContext& ctx,
                                 std::ostream& progress, bool detailed) {
  std::vector<ClaimRun> runs;
  for (const Claim* c : claims) {
    ClaimRun run{c, {}, 0, {}};
    if (detailed) {
      progress << "claim " << c->name << ": " << c->statement << "\n  (" << c->reference << ")\n";
      if (c->samples) progress << "  seed " << ctx.seed << "\n";
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      c->run(ctx, run.verdict);
    } catch (const std::exception& e) {
      run.error = e.what();
    }
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (detailed) {
      for (const auto& n : run.verdict.notes()) progress << "  " << n << "\n";
      for (const auto& f : run.verdict.failures()) progress << "  FAILED: " << f << "\n";
      if (run.verdict.cases() == 0) progress << "  FAILED: no case was checked\n";
      if (!run.error.empty()) progress << "  ERROR: " << run.error << "\n";
      progress << "  " << run.verdict.cases() << " cases, " << run.verdict.failed_cases()
               << " failed: " << (run.passed() ? "PASS" : "FAIL") << "\n";
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

void print_table(const std::vector<ClaimRun>& runs, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "%-36s %12s  %-7s %9s\n", "claim", "cases", "verdict", "seconds");
  out << line;
  int passed = 0, failed = 0;
  for (const auto& r : runs) {
    std::snprintf(line, sizeof line, "%-36s %12lld  %-7s %9.3f\n", r.claim->name,
                  static_cast<long long>(r.verdict.cases()), r.passed() ? "PASS" : "FAIL",
                  r.seconds);
    out << line;
    (r.passed() ? passed : failed)++;
  }
  out << passed << " passed, " << failed << " failed\n";
}

nlohmann::json report_json(const std::vector<ClaimRun>& runs, const ClaimContext& ctx) {
  nlohmann::json claims = nlohmann::json::array();
  int passed = 0;
  for (const auto& r : runs) {
    nlohmann::json c = {{"name", r.claim->name},
                        {"statement", r.claim->statement},
                        {"reference", r.claim->reference},
                        {"cases", r.verdict.cases()},
                        {"failed_cases", r.verdict.failed_cases()},
                        {"verdict", r.passed() ? "pass" : "fail"},
                        {"seconds", r.seconds},
                        {"notes", r.verdict.notes()},
                        {"failures", r.verdict.failures()}};
    if (r.claim->samples) c["seed"] = ctx.seed;
    if (!r.error.empty()) c["error"] = r.error;
    if (r.verdict.cases() == 0) c["failures"].push_back("no case was checked");
    passed += r.passed();
    claims.push_back(std::move(c));
  }
  return {{"seed", ctx.seed},
          {"claims", claims},
          {"passed", passed},
          {"failed", static_cast<int>(runs.size()) - passed}};
}

}  // namespace hexable::proofs
