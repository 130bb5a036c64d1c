// Sub-commands of the `hexable` CLI register themselves: each tools/<name>.cpp defines one
// with HEXABLE_COMMAND, which receives its CLI11 sub-app to add options and a callback to.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace hexable::cli {

using CommandSetup = void (*)(CLI::App& sub);

struct CommandRegistrar {
  CommandRegistrar(const char* name, const char* summary, CommandSetup setup);
};

void add_all_commands(CLI::App& app);  // in name order

// Writes `text` to `path`, or to stdout when path is "-" or empty, and says "wrote PATH" on
// stderr when `announce`. Refuses to overwrite an input file given in `inputs` (the commands
// check their outputs up front with OutputPlan, tools/outputs.h; this is the last guard). A
// failed write names the system's reason.
void write_output(const std::string& path, const std::string& text, const std::vector<std::string>& inputs = {},
                  bool announce = true);

}  // namespace hexable::cli

#define HEXABLE_COMMAND(NAME, SUMMARY)                                              \
  static void hexable_command_##NAME(CLI::App& sub);                                \
  static const ::hexable::cli::CommandRegistrar hexable_command_registrar_##NAME{   \
      #NAME, SUMMARY, &hexable_command_##NAME};                                     \
  static void hexable_command_##NAME(CLI::App& sub)
