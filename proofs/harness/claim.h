// A claim: a statement from the thesis checked over an explicit set of cases. Each claim lives
// in its own file proofs/<name>.cpp and registers itself with HEXABLE_CLAIM; `hexable verify`
// runs them all, and ctest runs each as `hexable verify --claim <name>`.
#pragma once
#include <chrono>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace hexable::proofs {

struct ClaimContext {
  std::uint64_t seed = 1;   // claims that sample derive all randomness from this seed
  std::string data_dir;     // the checked-in data/ folder (tables, meshes, data/hexme/)
};

// Collects the outcome of one claim: every check() is one case; the first few failures are kept
// with their messages; note() adds a line to the report (counts, tables, witnesses). A claim
// that checked no case has shown nothing and does not pass.
class Verdict {
 public:
  bool check(bool ok, const std::string& what_failed);
  void note(const std::string& line) { notes_.push_back(line); }
  void fail(const std::string& why) { check(false, why); }
  void add_cases(std::int64_t n) { cases_ += n; }  // for cases checked in bulk by exact code
  // A sampling claim's floor: fails unless at least `minimum` of its samples really exercised
  // `what` (a claim that filters or skips cases must not pass on too few), and notes the count.
  bool floor(std::int64_t exercised, std::int64_t minimum, const std::string& what);

  std::int64_t cases() const { return cases_; }
  std::int64_t failed_cases() const { return failed_; }
  bool passed() const { return failed_ == 0 && cases_ > 0; }
  const std::vector<std::string>& notes() const { return notes_; }
  const std::vector<std::string>& failures() const { return failures_; }

 private:
  static constexpr std::size_t kKeptFailures = 20;
  std::int64_t cases_ = 0, failed_ = 0;
  std::vector<std::string> notes_, failures_;
};

using ClaimFn = void (*)(const ClaimContext&, Verdict&);

struct Claim {
  const char* name;       // equals the file stem in proofs/
  const char* statement;  // the claim as a sentence
  const char* reference;  // thesis section / equation / line numbers
  bool samples;           // uses the seed
  ClaimFn run;
};

const std::vector<Claim>& all_claims();  // sorted by name
const Claim* find_claim(const std::string& name);

struct ClaimRegistrar {
  explicit ClaimRegistrar(const Claim& c);
};

}  // namespace hexable::proofs

// Usage:  HEXABLE_CLAIM(group_closure, "statement", "thesis 4.2", false) { v.check(...); }
#define HEXABLE_CLAIM(NAME, STATEMENT, REFERENCE, SAMPLES)                                  \
  static void hexable_claim_##NAME(const ::hexable::proofs::ClaimContext& ctx,             \
                                   ::hexable::proofs::Verdict& v);                          \
  static const ::hexable::proofs::ClaimRegistrar hexable_claim_registrar_##NAME{            \
      {#NAME, STATEMENT, REFERENCE, SAMPLES, &hexable_claim_##NAME}};                       \
  static void hexable_claim_##NAME([[maybe_unused]] const ::hexable::proofs::ClaimContext& ctx, \
                                   [[maybe_unused]] ::hexable::proofs::Verdict& v)
