// An output folder that appears whole or not at all: work goes into a
// temporary sibling, commit() renames it into place; a StagedDir that is
// destroyed uncommitted removes its temporary folder. An existing folder is
// never touched unless `replace` is set, and then only at commit().
// SIGTERM, SIGINT, SIGHUP, SIGQUIT and SIGPIPE remove the temporary folder
// too; one left by a killed process (SIGKILL) is swept by the next StagedDir
// for the same path.
#pragma once

#include <filesystem>
#include <string>

namespace parkrl {

class StagedDir {
 public:
  // Throws InputError if `final_dir` exists and !replace.
  StagedDir(std::filesystem::path final_dir, bool replace);
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  std::string staging_text_;  // registered with the signal handler: must outlive the registration
  bool replace_ = false;
  bool committed_ = false;
};

// Writes a whole file (inside a StagedDir); throws std::runtime_error naming it.
void write_text(const std::filesystem::path& path, const std::string& text);

}  // namespace parkrl
