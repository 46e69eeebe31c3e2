// CRC-32C (Castagnoli), as TFRecord files (TensorBoard's event files) frame
// their records, and as parkrl checkpoints check their weights. Written here
// because Debian packages no C++ CRC-32C library; table-driven, one table
// built on first use (thread-safe static initialisation).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace parkrl {

inline uint32_t crc32c(const void* data, size_t n, uint32_t crc = 0) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  const auto* p = static_cast<const uint8_t*>(data);
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

// TFRecord's masked CRC.
inline uint32_t masked_crc32c(const void* data, size_t n) {
  const uint32_t c = crc32c(data, n);
  return ((c >> 15) | (c << 17)) + 0xA282EAD8u;
}

}  // namespace parkrl
