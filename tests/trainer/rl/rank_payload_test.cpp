// The payloads ranks exchange: what is written is read back, in order.
#include "trainer/rl/rank_payload.h"

#include <gtest/gtest.h>

namespace parkrl {
namespace {

TEST(RankPayload, EpisodeEndsRoundTripInRankOrder) {
  const std::vector<EpisodeEnd> rank0 = {{12.5, 40, true, false, "bay_easy"}, {-3.0, 400, false, true, ""}};
  const std::vector<EpisodeEnd> rank1 = {{1e300, 1, false, false, std::string("a\0b", 3)}};
  const std::vector<EpisodeEnd> all =
      decode_episode_ends({encode_episode_ends(rank0), encode_episode_ends({}), encode_episode_ends(rank1)});
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].episode_return, 12.5);
  EXPECT_EQ(all[0].length, 40);
  EXPECT_TRUE(all[0].success);
  EXPECT_EQ(all[0].level, "bay_easy");
  EXPECT_TRUE(all[1].collision);
  EXPECT_EQ(all[1].level, "");
  EXPECT_EQ(all[2].episode_return, 1e300);
  EXPECT_EQ(all[2].level, std::string("a\0b", 3));  // byte strings, not C strings
}

TEST(RankPayload, FieldsReadBackAndATruncatedPayloadThrows) {
  PayloadWriter w;
  w.put_bytes(std::string("safetensors\0bytes", 17));
  w.put<int32_t>(-7);
  w.put_bytes("{}");
  PayloadReader r(w.bytes());
  EXPECT_EQ(r.get_bytes(), std::string("safetensors\0bytes", 17));
  EXPECT_EQ(r.get<int32_t>(), -7);
  EXPECT_EQ(r.get_bytes(), "{}");
  EXPECT_TRUE(r.done());
  const std::string cut = w.bytes().substr(0, 20);
  PayloadReader short_reader(cut);
  EXPECT_THROW(short_reader.get_bytes(), std::runtime_error);
}

}  // namespace
}  // namespace parkrl
