// Byte payloads between ranks: numbers and length-prefixed byte strings in
// one std::string, for Communicator's gather and all_gather (which move
// opaque bytes). Both ends are the same build on the same kind of machine,
// so numbers travel in native byte order.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "trainer/rl/batch_env.h"

namespace parkrl {

class PayloadWriter {
 public:
  template <typename T>
  void put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void put_bytes(std::string_view bytes) {
    put<uint64_t>(bytes.size());
    bytes_.append(bytes);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what a PayloadWriter wrote, in the same order; a payload that ends
// early is a programming error between ranks (std::runtime_error).
class PayloadReader {
 public:
  explicit PayloadReader(std::string_view bytes) : bytes_(bytes) {}
  bool done() const { return at_ == bytes_.size(); }
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string get_bytes() {
    const uint64_t n = get<uint64_t>();
    need(n);
    std::string out(bytes_.substr(at_, n));
    at_ += n;
    return out;
  }

 private:
  void need(uint64_t n) const {
    if (n > bytes_.size() - at_) throw std::runtime_error("rank payload: truncated");
  }
  std::string_view bytes_;
  size_t at_ = 0;
};

// Episode ends as one payload per rank, and every rank's back in rank order.
std::string encode_episode_ends(const std::vector<EpisodeEnd>& ends);
std::vector<EpisodeEnd> decode_episode_ends(const std::vector<std::string>& payloads);

}  // namespace parkrl
