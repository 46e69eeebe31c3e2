// progress.csv written, cut back on resume and read back.
#include "trainer/io/progress_log.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/text_file.h"
#include "test_paths.h"

namespace parkrl {
namespace {

TEST(ProgressLog, RowsWrittenReadBackAsNamedColumns) {
  const auto csv = test::temp_dir("progress_rows") / "progress.csv";
  {
    ProgressCsvWriter w(csv, false, 0);
    w.write({{"step", 100}, {"wall_s", 1.5}, {"return_mean", -0.125}});
    w.write({{"step", 200}, {"wall_s", 3.0}, {"return_mean", 1.0 / 3.0}});
  }
  EXPECT_EQ(read_text_file(csv.string()), "step,wall_s,return_mean\n100,1.5,-0.125\n200,3,0.333333333\n");
  const ProgressLog log = read_progress_log(csv);
  ASSERT_EQ(log.names.size(), 3u);
  EXPECT_TRUE(log.has("return_mean"));
  EXPECT_FALSE(log.has("success_rate"));
  EXPECT_DOUBLE_EQ(log.column("step")[1], 200.0);
  EXPECT_NEAR(log.column("return_mean")[1], 1.0 / 3.0, 1e-9);
  EXPECT_NE(test::message_of([&] { log.column("success_rate"); }).find("no column 'success_rate'"), std::string::npos);
}

TEST(ProgressLog, ResumeDropsTheRowsAfterTheCheckpointAndAppends) {
  const auto csv = test::temp_dir("progress_resume") / "progress.csv";
  write_text_file_atomic(csv.string(), "step,wall_s\n100,1\n200,2\n300,3\n");
  {
    ProgressCsvWriter w(csv, true, 200);
    w.write({{"step", 300}, {"wall_s", 0.5}});  // the resumed process's clock starts at 0
  }
  EXPECT_EQ(read_text_file(csv.string()), "step,wall_s\n100,1\n200,2\n300,0.5\n");
  // Training time adds the segments: 2 s, then 0.5 s after the resume.
  const TrainingTime t = training_time(read_progress_log(csv));
  EXPECT_EQ(t.steps, 300);
  EXPECT_NEAR(t.wall_s, 2.5, 1e-12);
}

TEST(ProgressLog, DamagedRowsAreBadInputWithFileAndLine) {
  const auto dir = test::temp_dir("progress_damaged");
  const auto csv = dir / "progress.csv";
  write_text_file_atomic(csv.string(), "step,wall_s\n100,1\nx00,2\n");
  const std::string resume = test::message_of([&] { ProgressCsvWriter(csv, true, 100); });
  EXPECT_NE(resume.find(csv.string() + ":3"), std::string::npos) << resume;
  EXPECT_NE(resume.find("'x00'"), std::string::npos) << resume;
  // Nothing was cut: the file is as it was.
  EXPECT_EQ(read_text_file(csv.string()), "step,wall_s\n100,1\nx00,2\n");
  const std::string read = test::message_of([&] { read_progress_log(csv); });
  EXPECT_NE(read.find(csv.string() + ":3"), std::string::npos) << read;
  write_text_file_atomic((dir / "other.csv").string(), "time,x\n1,2\n");
  EXPECT_NE(test::message_of([&] { read_progress_log(dir / "other.csv"); }).find("first column is not 'step'"),
            std::string::npos);
}

}  // namespace
}  // namespace parkrl
