// TensorBoard event files: scalars as tf.Event protocol buffers in TFRecord
// framing, so `tensorboard --logdir runs/` plots a run. The few protobuf
// fields needed are encoded by hand (Debian packages no TensorBoard writer
// for C++). Writes are flushed, so a crash loses nothing. Not thread-safe.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace parkrl {

class TensorBoardWriter {
 public:
  // Creates DIR/events.out.tfevents.<unix time>.parkrl and writes the
  // file-version record.
  explicit TensorBoardWriter(const std::string& dir);
  // Resumes the newest parkrl event file in DIR (or creates one): keeps its
  // records up to `resume_step`, as the resumed progress.csv keeps its rows,
  // drops a record cut short by a crash, and appends, so that TensorBoard
  // shows one run however often it was resumed.
  TensorBoardWriter(const std::string& dir, int64_t resume_step);
  void scalar(const std::string& tag, double value, int64_t step);
  const std::string& path() const { return path_; }

 private:
  void write_record(const std::string& payload);
  std::string path_;
  std::ofstream out_;
};

// Reads back the (tag, value, step) scalars of an event file, checking each
// record's CRCs; throws std::runtime_error on a damaged file. For tests and
// tools.
struct ScalarEvent {
  std::string tag;
  double value;
  int64_t step;
};
std::vector<ScalarEvent> read_tensorboard_scalars(const std::string& path);

}  // namespace parkrl
