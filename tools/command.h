// Sub-commands of the `hexable` CLI register themselves: each tools/<name>.cpp defines one
// with HEXABLE_COMMAND, which receives its CLI11 sub-app to add options and a callback to.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace hexable::cli {

using CommandSetup = void (*)(CLI::App& sub);

struct CommandRegistrar {
  CommandRegistrar(const char* name, const char* summary, CommandSetup setup);
};

void add_all_commands(CLI::App& app);  // in name order

// Writes `text` to `path`, or to stdout when path is "-" or empty. Refuses to overwrite an
// input file given in `inputs` (nothing the user gave is overwritten).
void write_output(const std::string& path, const std::string& text,
                  const std::vector<std::string>& inputs = {});

}  // namespace hexable::cli

#define HEXABLE_COMMAND(NAME, SUMMARY)                                              \
  static void hexable_command_##NAME(CLI::App& sub);                                \
  static const ::hexable::cli::CommandRegistrar hexable_command_registrar_##NAME{   \
      #NAME, SUMMARY, &hexable_command_##NAME};                                     \
  static void hexable_command_##NAME(CLI::App& sub)
