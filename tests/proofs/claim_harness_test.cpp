// The claim harness (proofs/harness/): a claim passes only when it checked at least one case and
// none failed; a floor below its minimum fails; what `hexable verify` reports says why.
#include <gtest/gtest.h>

#include <deque>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "proofs/harness/claim.h"
#include "proofs/harness/runner.h"

namespace {

using hexable::proofs::Claim;
using hexable::proofs::ClaimContext;
using hexable::proofs::ClaimRun;
using hexable::proofs::Verdict;

void checks_nothing(const ClaimContext&, Verdict& v) { v.note("looked at nothing"); }
void checks_one(const ClaimContext&, Verdict& v) { v.check(true, "unused"); }
void fails_one(const ClaimContext&, Verdict& v) {
  v.check(true, "unused");
  v.check(false, "the second case failed");
}
void floor_missed(const ClaimContext&, Verdict& v) { v.floor(3, 4, "inputs repaired"); }
void floor_met(const ClaimContext&, Verdict& v) { v.floor(4, 4, "inputs repaired"); }
void bulk_only(const ClaimContext&, Verdict& v) { v.add_cases(10); }
void throws(const ClaimContext&, Verdict& v) {
  v.check(true, "unused");
  throw std::runtime_error("boom");
}

ClaimRun run_one(const char* name, hexable::proofs::ClaimFn fn, std::string* progress = nullptr) {
  static std::deque<Claim> kept;  // the runs point at their claims: stable addresses
  kept.push_back({name, "a test claim", "none", false, fn});
  std::ostringstream out;
  auto runs = hexable::proofs::run_claims({&kept.back()}, ClaimContext{}, out, true);
  if (progress) *progress = out.str();
  return runs.at(0);
}

}  // namespace

TEST(ClaimHarness, A_claim_that_checks_no_case_fails_and_says_so) {
  std::string progress;
  const ClaimRun r = run_one("empty", &checks_nothing, &progress);
  EXPECT_EQ(r.verdict.cases(), 0);
  EXPECT_FALSE(r.verdict.passed());
  EXPECT_FALSE(r.passed());
  EXPECT_NE(progress.find("FAILED: no case was checked"), std::string::npos) << progress;
  EXPECT_NE(progress.find("FAIL\n"), std::string::npos) << progress;
  const nlohmann::json j = hexable::proofs::report_json({r}, ClaimContext{});
  EXPECT_EQ(j["failed"], 1);
  EXPECT_EQ(j["claims"][0]["verdict"], "fail");
  EXPECT_EQ(j["claims"][0]["failures"][0], "no case was checked");
  std::ostringstream table;
  hexable::proofs::print_table({r}, table);
  EXPECT_NE(table.str().find("0 passed, 1 failed"), std::string::npos) << table.str();
}

TEST(ClaimHarness, One_passing_case_or_cases_in_bulk_pass) {
  EXPECT_TRUE(run_one("one", &checks_one).passed());
  EXPECT_TRUE(run_one("bulk", &bulk_only).passed());
}

TEST(ClaimHarness, A_failed_case_an_exception_or_a_missed_floor_fails) {
  const ClaimRun failed = run_one("fails", &fails_one);
  EXPECT_FALSE(failed.passed());
  EXPECT_EQ(failed.verdict.cases(), 2);
  EXPECT_EQ(failed.verdict.failures(), std::vector<std::string>{"the second case failed"});
  const ClaimRun thrown = run_one("throws", &throws);
  EXPECT_FALSE(thrown.passed());
  EXPECT_EQ(thrown.error, "boom");
  const ClaimRun missed = run_one("missed", &floor_missed);
  EXPECT_FALSE(missed.passed());
  EXPECT_EQ(missed.verdict.failures().at(0), "only 3 inputs repaired, below the floor of 4");
  EXPECT_TRUE(run_one("met", &floor_met).passed());
}
