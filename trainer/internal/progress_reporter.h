// What the training loop tells the user, on rank 0 only: a row per log
// interval to progress.csv and TensorBoard, a progress line on the console,
// and the curriculum's changes to curriculum.log (and the console). On the
// other ranks every call is a no-op.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>

#include "trainer/io/progress_log.h"
#include "trainer/io/tensorboard.h"

namespace parkrl {

// The console line's figures (the CSV row has them and more).
struct ProgressLine {
  int64_t steps = 0;
  int64_t total_steps = 0;
  double steps_per_s = 0.0;
  double return_mean = 0.0;
  double success_rate = 0.0;
  double collision_rate = 0.0;
  std::string lesson;
};

class ProgressReporter {
 public:
  // Opens the run folder's logs when `root`; on resume they are cut back to
  // `resume_step` and appended to. `console` may be null.
  ProgressReporter(bool root, const std::filesystem::path& run, bool resume, int64_t resume_step, std::ostream* console);
  void curriculum_change(int64_t steps, const std::string& change);
  void row(const LogRow& row, int64_t steps);
  void line(const ProgressLine& p);

 private:
  std::ostream* console_ = nullptr;
  std::unique_ptr<ProgressCsvWriter> csv_;
  std::unique_ptr<TensorBoardWriter> tensorboard_;
  std::ofstream lessons_;
};

// "1h05m" or "4m09s".
std::string duration_text(double seconds);

}  // namespace parkrl
