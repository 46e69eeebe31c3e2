// Error locations: located() puts "file:line: " (or "file: ") before the
// message, and unlocated() takes exactly that prefix off again, and nothing
// of a message that another file's prefix leads.
#include "core/error.h"

#include <gtest/gtest.h>

namespace parkrl {
namespace {

TEST(ErrorLocation, UnlocatedUndoesLocated) {
  EXPECT_EQ(unlocated(located("a/s.yaml", 12, "key 'x': is not a known key"), "a/s.yaml"), "key 'x': is not a known key");
  EXPECT_EQ(unlocated(located("a/s.yaml", 0, "empty scenario file"), "a/s.yaml"), "empty scenario file");
  EXPECT_EQ(unlocated(located("b.yaml", 3, "key 'x': bad"), "a/s.yaml"), "b.yaml:3: key 'x': bad");
  EXPECT_EQ(unlocated("a/s.yaml.bak: odd", "a/s.yaml"), "a/s.yaml.bak: odd");
}

}  // namespace
}  // namespace parkrl
