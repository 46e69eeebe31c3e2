// CRC-32C (Castagnoli), as TFRecord files (TensorBoard's event files) frame
// their records, and as parkrl checkpoints check their weights: Boost.CRC
// with the Castagnoli polynomial, reflected, all-ones initial value and
// final XOR (the check value of "123456789" is 0xE3069283, tested).
#pragma once

#include <boost/crc.hpp>

#include <cstddef>
#include <cstdint>

namespace parkrl {

// Over several buffers in turn, as if they were one.
class Crc32c {
 public:
  void update(const void* data, size_t n) { crc_.process_bytes(data, n); }
  uint32_t value() const { return crc_.checksum(); }

 private:
  boost::crc_optimal<32, 0x1EDC6F41, 0xFFFFFFFF, 0xFFFFFFFF, true, true> crc_;
};

inline uint32_t crc32c(const void* data, size_t n) {
  Crc32c crc;
  crc.update(data, n);
  return crc.value();
}

// TFRecord's masked CRC.
inline uint32_t masked_crc32c(const void* data, size_t n) {
  const uint32_t c = crc32c(data, n);
  return ((c >> 15) | (c << 17)) + 0xA282EAD8u;
}

}  // namespace parkrl
