#include "proofs/harness/claim.h"

#include <algorithm>
#include <stdexcept>

namespace hexable::proofs {
namespace {
std::vector<Claim>& registry() {
  static std::vector<Claim> claims;
  return claims;
}
}  // namespace

bool Verdict::check(bool ok, const std::string& what_failed) {
  ++cases_;
  if (!ok) {
    ++failed_;
    if (failures_.size() < kKeptFailures) failures_.push_back(what_failed);
  }
  return ok;
}

bool Verdict::floor(std::int64_t exercised, std::int64_t minimum, const std::string& what) {
  note(std::to_string(exercised) + " " + what + " (floor " + std::to_string(minimum) + ")");
  return check(exercised >= minimum, "only " + std::to_string(exercised) + " " + what + ", below the floor of " +
                                         std::to_string(minimum));
}

ClaimRegistrar::ClaimRegistrar(const Claim& c) {
  auto& r = registry();
  for (const auto& other : r)
    if (std::string(other.name) == c.name)
      throw std::logic_error(std::string("claim registered twice: ") + c.name);
  r.push_back(c);
  std::sort(r.begin(), r.end(),
            [](const Claim& a, const Claim& b) { return std::string(a.name) < b.name; });
}

const std::vector<Claim>& all_claims() { return registry(); }

const Claim* find_claim(const std::string& name) {
  for (const auto& c : registry())
    if (name == c.name) return &c;
  return nullptr;
}

}  // namespace hexable::proofs
