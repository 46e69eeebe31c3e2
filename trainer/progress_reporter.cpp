#include "progress_reporter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace parkrl {

ProgressReporter::ProgressReporter(bool root, const std::filesystem::path& run, bool resume, int64_t resume_step,
                                   std::ostream* console)
    : console_(root ? console : nullptr) {
  if (!root) return;
  csv_ = std::make_unique<ProgressCsvWriter>(run / "progress.csv", resume, resume_step);
  tensorboard_ = resume ? std::make_unique<TensorBoardWriter>(run.string(), resume_step)
                        : std::make_unique<TensorBoardWriter>(run.string());
  lessons_.open(run / "curriculum.log", std::ios::app);
}

void ProgressReporter::curriculum_change(int64_t steps, const std::string& change) {
  const std::string text = "step " + std::to_string(steps) + ": " + change;
  if (lessons_.is_open()) lessons_ << text << "\n" << std::flush;
  if (console_) *console_ << "curriculum: " << text << "\n";
}

void ProgressReporter::row(const LogRow& row, int64_t steps) {
  if (!csv_) return;
  csv_->write(row);
  for (const auto& [key, value] : row) {
    if (key != "step") tensorboard_->scalar(key, value, steps);
  }
}

void ProgressReporter::line(const ProgressLine& p) {
  if (!console_) return;
  char text[256];
  std::snprintf(text, sizeof(text),
                "step %10lld/%lld  %7.0f steps/s  ETA %s  return %9.2f  success %.2f  collision %.2f  lesson %s\n",
                static_cast<long long>(p.steps), static_cast<long long>(p.total_steps), p.steps_per_s,
                duration_text((p.total_steps - p.steps) / std::max(p.steps_per_s, 1e-9)).c_str(), p.return_mean,
                p.success_rate, p.collision_rate, p.lesson.c_str());
  *console_ << text << std::flush;
}

std::string duration_text(double s) {
  s = std::max(0.0, s);
  char b[32];
  if (s >= 3600) {
    std::snprintf(b, sizeof(b), "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600) / 60));
  } else {
    std::snprintf(b, sizeof(b), "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
  }
  return b;
}

}  // namespace parkrl
