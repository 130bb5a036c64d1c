// The files a command will write, checked right after parsing and before any work: a command
// refuses up front rather than failing on its output after minutes of computing, and never
// half-succeeds. Nothing the user gave is overwritten, and a file the user did not name (the
// tet mesh written beside `merge --write-graph g.json`) is overwritten only with --force.
#pragma once
#include <string>
#include <vector>

namespace hexable::cli {

class OutputPlan {
 public:
  // Paths that are read: no output may be one of them. Empty paths are ignored.
  OutputPlan& input(const std::string& path);
  // A file to write, named by `option` in messages; "" and "-" (stdout) are ignored.
  // `named`: false for a file derived from another name, which must not exist unless `force`.
  OutputPlan& output(const std::string& path, const std::string& option, bool named = true);
  // A folder to write files into (created with its parents): the nearest existing ancestor
  // must be a writable folder.
  OutputPlan& folder(const std::string& path, const std::string& option);
  OutputPlan& force(bool yes);
  // Throws hexable::Error with the reason for the first output that cannot be written.
  void check() const;

 private:
  struct Entry {
    std::string path, option;
    bool named = true, folder = false;
  };
  std::vector<std::string> inputs_;
  std::vector<Entry> outputs_;
  bool force_ = false;
};

// "wrote FILE" on stderr after a file is written, so a user sees what a run produced.
void report_written(const std::string& path);

}  // namespace hexable::cli
