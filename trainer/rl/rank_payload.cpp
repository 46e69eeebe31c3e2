#include "trainer/rl/rank_payload.h"

namespace parkrl {

std::string encode_episode_ends(const std::vector<EpisodeEnd>& ends) {
  PayloadWriter w;
  for (const EpisodeEnd& e : ends) {
    w.put<double>(e.episode_return);
    w.put<int32_t>(e.length);
    w.put<uint8_t>(e.success);
    w.put<uint8_t>(e.collision);
    w.put_bytes(e.level);
  }
  return w.bytes();
}

std::vector<EpisodeEnd> decode_episode_ends(const std::vector<std::string>& payloads) {
  std::vector<EpisodeEnd> ends;
  for (const std::string& p : payloads) {
    PayloadReader r(p);
    while (!r.done()) {
      EpisodeEnd e;
      e.episode_return = r.get<double>();
      e.length = r.get<int32_t>();
      e.success = r.get<uint8_t>() != 0;
      e.collision = r.get<uint8_t>() != 0;
      e.level = r.get_bytes();
      ends.push_back(std::move(e));
    }
  }
  return ends;
}

}  // namespace parkrl
