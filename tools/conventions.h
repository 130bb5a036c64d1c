// The conventions every sub-command shares (README, "The command line"): one spelling per
// option, plain lists of choices, seeds that are never negative, and the `format` and
// `version` keys that open every JSON report (docs/formats.md).
#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hexable::cli {

// Rejects a negative seed ("-1" would otherwise become 2^64 - 1 in an unsigned option).
CLI::Validator seed_check();

// One of `names`; the error lists them all ("must be one of full, thesis, llx12, jhw14").
CLI::Validator choice_check(const std::vector<std::string>& names);

// `-o,--output FILE` (`--out` kept as an alias).
CLI::Option* add_output_option(CLI::App& sub, std::string& path, const std::string& help);

// `--vertex-types PATH`: the folder of interior.json and boundary.json, or interior.json in it
// (`--types` kept as an alias). `path` starts as the installed tables beside the binary
// (../share/hexable/vertex_types) when they exist, else the source tree's data folder's.
CLI::Option* add_vertex_types_option(CLI::App& sub, std::string& path);

// The folder of the tables a --vertex-types value names.
std::string vertex_types_folder(const std::string& path);

// {"format": "hexable-<command>", "version": 1}: the head of `command`'s JSON report.
nlohmann::ordered_json report_head(const std::string& command);

}  // namespace hexable::cli
