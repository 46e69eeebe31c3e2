// safetensors files (Hugging Face's format: an 8-byte little-endian header
// length, a JSON header naming each tensor's dtype, shape and byte range,
// then the raw little-endian data), so Python users can load parkrl weights
// with numpy or torch. The reader validates every offset and refuses a
// truncated or inconsistent file with an InputError naming it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace parkrl {

struct Tensor {
  std::string dtype;             // "F32" or "F64"
  std::vector<int64_t> shape;
  std::vector<uint8_t> bytes;    // little-endian, row-major

  static Tensor f32(std::vector<int64_t> shape, const float* data);
  static Tensor f64(std::vector<int64_t> shape, const double* data);
  int64_t elements() const;
  std::vector<float> as_f32() const;   // InputError for another dtype
  std::vector<double> as_f64() const;
};

using TensorMap = std::map<std::string, Tensor>;

// The whole file as bytes (sorted by name), with an optional
// "__metadata__" string map.
std::string safetensors_bytes(const TensorMap& tensors, const std::map<std::string, std::string>& metadata = {});
void write_safetensors(const std::string& path, const TensorMap& tensors,
                       const std::map<std::string, std::string>& metadata = {});
TensorMap read_safetensors(const std::string& path);
TensorMap parse_safetensors(const std::string& bytes, const std::string& file);

}  // namespace parkrl
