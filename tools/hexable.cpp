// The `hexable` command line: sub-commands register themselves (tools/command.h).
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "core/util/error.h"
#include "tools/command.h"
#include "tools/outputs.h"

namespace hexable::cli {
namespace {
struct Entry {
  std::string name, summary;
  CommandSetup setup;
};
std::vector<Entry>& commands() {
  static std::vector<Entry> list;
  return list;
}
}  // namespace

CommandRegistrar::CommandRegistrar(const char* name, const char* summary, CommandSetup setup) {
  commands().push_back({name, summary, setup});
}

void add_all_commands(CLI::App& app) {
  auto list = commands();
  std::sort(list.begin(), list.end(), [](const Entry& a, const Entry& b) { return a.name < b.name; });
  for (const auto& e : list) e.setup(*app.add_subcommand(e.name, e.summary));
}

void write_output(const std::string& path, const std::string& text, const std::vector<std::string>& inputs,
                  bool announce) {
  if (path.empty() || path == "-") {
    std::cout << text;
    return;
  }
  namespace fs = std::filesystem;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (fs::exists(in) && fs::exists(path) && fs::equivalent(in, path, ec))
      throw Error("refusing to overwrite the input file " + path);
  }
  errno = 0;
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot write " + path + ": " + std::strerror(errno));
  out << text;
  out.flush();
  if (!out) throw Error("error while writing " + path + ": " + std::strerror(errno));
  if (announce) report_written(path);
}

}  // namespace hexable::cli

int main(int argc, char** argv) {
  CLI::App app{
      "hexable: exact topology of 3D frame fields and hex meshes (octahedral group, vertex "
      "types, singularity graphs), and a harness that checks the thesis's claims.\n"
      "Run `hexable verify` to check every claim, `hexable <command> --help` for details."};
  app.footer(
      "Exit status: 0 an answer (also INFEASIBLE, a failed precheck, a field that is not meshable), "
      "1 bad input or a failure (the error on stderr; nothing is written), 2 a usage error (unknown "
      "option, bad option value).");
  app.set_version_flag("--version", std::string("hexable ") + HEXABLE_VERSION);
  app.require_subcommand(1);
  hexable::cli::add_all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {  // thrown by a command's callback: its own status
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the usage error
    return code == 0 ? 0 : 2;
  } catch (const hexable::Error& e) {
    std::cerr << "hexable: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "hexable: unexpected error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
