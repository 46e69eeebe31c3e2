// A run's progress.csv read back (the trainer writes it, trainer.cpp): named
// columns of numbers, for learning curves and training times.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace parkrl {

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
