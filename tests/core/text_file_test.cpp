// Atomic writes: the file is replaced whole, no temporary is left beside
// it, an unwritable place is an error naming the path, and a failed
// library write leaves the old file.
#include "core/text_file.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "test_paths.h"

namespace parkrl {
namespace {

TEST(TextFile, AtomicWriteReplacesTheFileAndLeavesNothingBeside) {
  const std::filesystem::path dir = test::temp_dir("text_file");
  const std::string file = (dir / "a.txt").string();
  write_text_file_atomic(file, "first\n");
  write_text_file_atomic(file, "second\n");
  EXPECT_EQ(read_text_file(file), "second\n");
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) entries += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(entries, 1) << "no temporary file is left";
  try {
    write_text_file_atomic((dir / "missing" / "b.txt").string(), "x");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/b.txt: cannot write file"), std::string::npos) << e.what();
  }
}

// A library writer that fails: the old file stays, the temporary goes; the
// temporary's name keeps the extension the library looks at.
TEST(TextFile, AFailedLibraryWriteKeepsTheOldFile) {
  const std::filesystem::path dir = test::temp_dir("file_atomic");
  const std::string file = (dir / "a.png").string();
  write_text_file_atomic(file, "old");
  std::string seen;
  EXPECT_THROW(write_file_atomic(
                   file,
                   [&](const std::string& tmp) {
                     seen = tmp;
                     write_text_file_atomic(tmp, "half");
                     throw std::runtime_error("the library gave up");
                   },
                   ".png"),
               std::runtime_error);
  EXPECT_EQ(std::filesystem::path(seen).extension(), ".png");
  EXPECT_FALSE(std::filesystem::exists(seen));
  EXPECT_EQ(read_text_file(file), "old");
}

// A text input meets a bound, not the memory: a device that never ends
// (a run file's path pointing at /dev/zero) is bad input.
TEST(TextFile, ReadingStopsAtTheBoundOfATextInput) {
  EXPECT_EQ(test::message_of([] { read_text_file("/dev/zero"); }),
            "/dev/zero: larger than 64 MiB, the bound of a text input (docs/input_limits.md)");
}

}  // namespace
}  // namespace parkrl
