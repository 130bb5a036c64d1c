#include "tools/conventions.h"

#include <filesystem>

namespace hexable::cli {

CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& s) {
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
          return std::string("a seed must be a non-negative integer, not '" + s + "'");
        return std::string();
      },
      "SEED");
}

CLI::Validator choice_check(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return CLI::Validator(
      [names, list](std::string& s) {
        for (const auto& n : names)
          if (s == n) return std::string();
        return "'" + s + "' is not one of " + list;
      },
      "");
}

CLI::Option* add_output_option(CLI::App& sub, std::string& path, const std::string& help) {
  return sub.add_option("-o,--output,--out", path, help);
}

namespace {
// The tables installed beside the binary (PREFIX/bin/hexable reads PREFIX/share/hexable/
// vertex_types, as `cmake --install` lays them out), else the source tree's (a build folder).
std::string default_vertex_types() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "hexable" / "vertex_types";
    if (std::filesystem::exists(installed / "interior.json", ec)) return installed.string();
  }
  return HEXABLE_DATA_DIR "/vertex_types";
}
}  // namespace

CLI::Option* add_vertex_types_option(CLI::App& sub, std::string& path) {
  path = default_vertex_types();
  return sub.add_option("--vertex-types,--types", path,
                        "Vertex type tables: their folder (interior.json, boundary.json) or interior.json in it "
                        "(--types is an older spelling)")
      ->capture_default_str()
      ->check(CLI::ExistingPath);  // a mistyped path would otherwise mean "no tables"
}

std::string vertex_types_folder(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.extension() == ".json" && !std::filesystem::is_directory(p)) return p.parent_path().string();
  return path;
}

nlohmann::ordered_json report_head(const std::string& command) {
  return {{"format", "hexable-" + command}, {"version", 1}};
}

}  // namespace hexable::cli
