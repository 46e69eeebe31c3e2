// A run's progress.csv: written by the training loop one row per log
// interval, and read back as named columns of numbers (learning curves,
// training times).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace parkrl {

// One row of named values, in column order.
using LogRow = std::vector<std::pair<std::string, double>>;

// Writes progress.csv: a header from the first row's names, then rows of
// %.9g numbers, flushed row by row. On resume the rows after the checkpoint's
// step are dropped first (they will be logged again); a row whose step cannot
// be read is an InputError naming the file and line.
class ProgressCsvWriter {
 public:
  ProgressCsvWriter(const std::filesystem::path& path, bool resume, int64_t resume_step);
  void write(const LogRow& row);

 private:
  std::ofstream out_;
  bool has_header_ = false;
};

struct ProgressLog {
  std::string path;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[i] holds names[i]
  bool has(const std::string& name) const;
  // InputError naming the file when the column is absent.
  const std::vector<double>& column(const std::string& name) const;
};

// InputError naming the file and line for a missing, empty or malformed log.
ProgressLog read_progress_log(const std::filesystem::path& csv);

// Training steps and wall time; a resumed process restarts its clock at 0,
// so the segments are added up. steps = -1 for an empty log.
struct TrainingTime {
  int64_t steps = -1;
  double wall_s = -1.0;
};
TrainingTime training_time(const ProgressLog& log);

}  // namespace parkrl
