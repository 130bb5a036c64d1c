// `hexable verify`: the main job. Runs every registered claim (proofs/), prints a table and
// exits non-zero if any claim fails.
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/util/error.h"
#include "proofs/harness/runner.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/outputs.h"

HEXABLE_COMMAND(verify, "Check every claim of the thesis that hexable implements; print a report") {
  struct Options {
    std::vector<std::string> only;
    std::string json_path;
    std::uint64_t seed = 1;
    std::string data_dir = HEXABLE_DATA_DIR;
    bool list = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  sub.add_option("--claim", opt->only, "Run only these claims (by name; repeatable)");
  sub.add_option("--json", opt->json_path, "Also write the report as JSON to FILE ('-' for stdout)");
  sub.add_option("--seed", opt->seed, "Seed for the claims that sample (printed in the report)")
      ->capture_default_str()
      ->check(hexable::cli::seed_check());
  sub.add_option("--data", opt->data_dir, "The data/ folder: the generated tables, meshes, data/hexme/")
      ->capture_default_str();
  sub.add_flag("--list", opt->list, "List the claims and exit");
  sub.add_flag("-q,--quiet", opt->quiet, "Print only the summary table");
  sub.callback([opt] {
    using namespace hexable::proofs;
    if (opt->list) {
      for (const auto& c : all_claims()) std::cout << c.name << "  " << c.statement << "\n";
      return;
    }
    hexable::cli::OutputPlan().output(opt->json_path, "--json").check();
    std::vector<const Claim*> selected;
    if (opt->only.empty()) {
      for (const auto& c : all_claims()) selected.push_back(&c);
    } else {
      for (const auto& name : opt->only) {
        const Claim* c = find_claim(name);
        if (!c) throw hexable::Error("no claim named '" + name + "' (see hexable verify --list)");
        selected.push_back(c);
      }
    }
    ClaimContext ctx{opt->seed, opt->data_dir};
    std::cout << "hexable verify: " << selected.size() << " claims, seed " << ctx.seed << "\n";
    const auto runs = run_claims(selected, ctx, std::cout, !opt->quiet);
    std::cout << "\n";
    print_table(runs, std::cout);
    if (!opt->json_path.empty()) {
      nlohmann::ordered_json j = hexable::cli::report_head("verify");
      j.update(nlohmann::ordered_json(report_json(runs, ctx)));
      hexable::cli::write_output(opt->json_path, j.dump(2) + "\n");
    }
    for (const auto& r : runs)
      if (!r.passed()) throw CLI::RuntimeError(1);
  });
}
