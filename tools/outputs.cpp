#include "tools/outputs.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "core/util/error.h"

namespace hexable::cli {
namespace fs = std::filesystem;
namespace {

// The folder a new file at `path` goes into ("." for a bare name).
fs::path folder_of(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// Why a file cannot be created in `dir`, or "" when it can.
std::string folder_problem(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status s = fs::status(dir, ec);
  if (!fs::exists(s)) return "the folder " + dir.string() + " does not exist";
  if (!fs::is_directory(s)) return dir.string() + " is not a folder";
  if (access(dir.c_str(), W_OK | X_OK) != 0)
    return "the folder " + dir.string() + " is not writable (" + std::strerror(errno) + ")";
  return "";
}

// Two paths naming one file, whether or not it exists yet.
bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

}  // namespace

OutputPlan& OutputPlan::input(const std::string& path) {
  if (!path.empty() && path != "-") inputs_.push_back(path);
  return *this;
}

OutputPlan& OutputPlan::output(const std::string& path, const std::string& option, bool named) {
  if (!path.empty() && path != "-") outputs_.push_back({path, option, named, false});
  return *this;
}

OutputPlan& OutputPlan::folder(const std::string& path, const std::string& option) {
  if (!path.empty()) outputs_.push_back({path, option, true, true});
  return *this;
}

OutputPlan& OutputPlan::force(bool yes) {
  force_ = yes;
  return *this;
}

void OutputPlan::check() const {
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    const Entry& o = outputs_[i];
    const fs::path p(o.path);
    const std::string head = "cannot write " + o.path + " (" + o.option + "): ";
    std::error_code ec;
    if (o.folder) {
      fs::path existing = p;
      while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
      if (existing.empty()) existing = ".";
      const std::string why = folder_problem(existing);
      if (!why.empty()) throw Error(head + why);
      continue;
    }
    const std::string why = folder_problem(folder_of(p));
    if (!why.empty()) throw Error(head + why);
    if (fs::is_directory(p, ec)) throw Error(head + "it is a folder");
    if (fs::exists(p, ec) && access(p.c_str(), W_OK) != 0)
      throw Error(head + "the file is not writable (" + std::strerror(errno) + ")");
    for (const std::string& in : inputs_)
      if (same_file(p, in)) throw Error(head + "it is the input " + in + " (nothing given is overwritten)");
    for (std::size_t k = 0; k < i; ++k)
      if (!outputs_[k].folder && same_file(p, outputs_[k].path))
        throw Error(head + "it is also the output of " + outputs_[k].option);
    if (!o.named && !force_ && fs::exists(p, ec))
      throw Error(head + "the file exists and was not named on the command line; give --force to replace it");
  }
}

void report_written(const std::string& path) { std::cerr << "hexable: wrote " << path << "\n"; }

}  // namespace hexable::cli
