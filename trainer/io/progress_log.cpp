#include "trainer/io/progress_log.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"

namespace parkrl {

namespace {

// The step that starts a progress.csv row.
int64_t row_step(const std::filesystem::path& path, int line_number, const std::string& line) {
  const std::string field = line.substr(0, line.find(','));
  int64_t step = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), step);
  if (ec != std::errc() || end != field.data() + field.size()) {
    throw_input_error(path.string(), line_number, "expected the step first in the row, found '" + field + "'");
  }
  return step;
}

}  // namespace

ProgressCsvWriter::ProgressCsvWriter(const std::filesystem::path& path, bool resume, int64_t resume_step) {
  if (resume && std::filesystem::exists(path)) {
    std::istringstream in(read_text_file(path.string()));
    std::string line, kept;
    for (int n = 1; std::getline(in, line); ++n) {
      if (n == 1 || row_step(path, n, line) <= resume_step) kept += line + "\n";
    }
    write_text_file_atomic(path.string(), kept);  // nothing is cut before every row has been read
    has_header_ = !kept.empty();
  }
  out_.open(path, std::ios::app);
}

void ProgressCsvWriter::write(const LogRow& row) {
  if (!has_header_) {
    for (size_t i = 0; i < row.size(); ++i) out_ << (i ? "," : "") << row[i].first;
    out_ << "\n";
    has_header_ = true;
  }
  char b[40];
  for (size_t i = 0; i < row.size(); ++i) {
    std::snprintf(b, sizeof(b), "%.9g", row[i].second);
    out_ << (i ? "," : "") << b;
  }
  out_ << "\n";
  out_.flush();
}

bool ProgressLog::has(const std::string& name) const { return std::find(names.begin(), names.end(), name) != names.end(); }

const std::vector<double>& ProgressLog::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw_input_error(path, 1, "no column '" + name + "'");
  return columns[static_cast<size_t>(it - names.begin())];
}

ProgressLog read_progress_log(const std::filesystem::path& csv) {
  ProgressLog log;
  log.path = csv.string();
  std::istringstream in(read_text_file(log.path));
  std::string line, cell;
  if (!std::getline(in, line) || line.empty()) throw_input_error(log.path, 1, "empty training log (no header)");
  std::istringstream header(line);
  while (std::getline(header, cell, ',')) log.names.push_back(cell);
  if (log.names.empty() || log.names[0] != "step") throw_input_error(log.path, 1, "not a progress.csv (first column is not 'step')");
  log.columns.resize(log.names.size());
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::istringstream row(line);
    size_t i = 0;
    while (std::getline(row, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || i >= log.names.size()) {
        throw_input_error(log.path, line_no, "malformed row: '" + line.substr(0, 60) + "'");
      }
      log.columns[i++].push_back(v);
    }
    if (i != log.names.size()) throw_input_error(log.path, line_no, "row has " + std::to_string(i) + " values, header " + std::to_string(log.names.size()));
  }
  if (log.columns[0].empty()) throw_input_error(log.path, 2, "the training log has no rows");
  return log;
}

TrainingTime training_time(const ProgressLog& log) {
  TrainingTime t;
  if (!log.has("wall_s") || log.columns[0].empty()) return t;
  const std::vector<double>& wall = log.column("wall_s");
  double segment_s = 0.0, finished_s = 0.0;
  for (double w : wall) {
    if (w < segment_s) finished_s += segment_s;
    segment_s = w;
  }
  t.steps = static_cast<int64_t>(log.columns[0].back());
  t.wall_s = finished_s + segment_s;
  return t;
}

}  // namespace parkrl
