#include "cli/atomic_dir.h"

#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include "core/error.h"

namespace parkrl {

namespace fs = std::filesystem;

StagedDir::StagedDir(fs::path final_dir, bool replace) : final_(std::move(final_dir)), replace_(replace) {
  if (fs::exists(final_) && !replace_) {
    throw InputError(final_.string() + ": already exists; choose another --out or pass --overwrite");
  }
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  fs::create_directories(parent);
  staging_ = parent / ("." + final_.filename().string() + ".tmp-" + std::to_string(getpid()));
  fs::remove_all(staging_);
  fs::create_directory(staging_);
}

StagedDir::~StagedDir() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

void StagedDir::commit() {
  if (fs::exists(final_)) {
    // Move the old folder aside first, so a failure leaves one of the two whole.
    const fs::path old = staging_.string() + ".old";
    fs::rename(final_, old);
    fs::rename(staging_, final_);
    fs::remove_all(old);
  } else {
    fs::rename(staging_, final_);
  }
  committed_ = true;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace parkrl
