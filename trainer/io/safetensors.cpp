#include "trainer/io/safetensors.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/json_text.h"

namespace parkrl {

namespace {
static_assert(sizeof(float) == 4 && sizeof(double) == 8);
// parkrl runs on little-endian machines (x86-64, aarch64), so the bytes are
// copied as they are.
template <typename T>
Tensor make(const char* dtype, std::vector<int64_t> shape, const T* data) {
  Tensor t{dtype, std::move(shape), {}};
  const size_t n = static_cast<size_t>(t.elements()) * sizeof(T);
  t.bytes.resize(n);
  if (n > 0) std::memcpy(t.bytes.data(), data, n);
  return t;
}
size_t dtype_size(const std::string& dtype) { return dtype == "F64" ? 8 : dtype == "F32" ? 4 : 0; }
}  // namespace

Tensor Tensor::f32(std::vector<int64_t> shape, const float* data) { return make("F32", std::move(shape), data); }
Tensor Tensor::f64(std::vector<int64_t> shape, const double* data) { return make("F64", std::move(shape), data); }

int64_t Tensor::elements() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

std::vector<float> Tensor::as_f32() const {
  if (dtype != "F32") throw InputError("tensor dtype is " + dtype + ", expected F32");
  std::vector<float> out(elements());
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), bytes.size());
  return out;
}

std::vector<double> Tensor::as_f64() const {
  if (dtype != "F64") throw InputError("tensor dtype is " + dtype + ", expected F64");
  std::vector<double> out(elements());
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), bytes.size());
  return out;
}

std::string safetensors_bytes(const TensorMap& tensors, const std::map<std::string, std::string>& metadata) {
  nlohmann::ordered_json header;
  if (!metadata.empty()) header["__metadata__"] = metadata;
  size_t offset = 0;
  for (const auto& [name, t] : tensors) {
    header[name] = {{"dtype", t.dtype}, {"shape", t.shape}, {"data_offsets", {offset, offset + t.bytes.size()}}};
    offset += t.bytes.size();
  }
  std::string json = header.dump();
  json.append((8 - json.size() % 8) % 8, ' ');  // the format pads the header to 8 bytes
  std::string out(8, '\0');
  const uint64_t len = json.size();
  std::memcpy(out.data(), &len, 8);
  out += json;
  for (const auto& [name, t] : tensors) out.append(reinterpret_cast<const char*>(t.bytes.data()), t.bytes.size());
  return out;
}

void write_safetensors(const std::string& path, const TensorMap& tensors,
                       const std::map<std::string, std::string>& metadata) {
  const std::string bytes = safetensors_bytes(tensors, metadata);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

TensorMap parse_safetensors(const std::string& bytes, const std::string& file) {
  auto fail = [&](const std::string& what) -> void { throw_input_error(file, 0, "safetensors: " + what); };
  if (bytes.size() < 8) fail("shorter than its 8-byte header length (truncated?)");
  uint64_t len = 0;
  std::memcpy(&len, bytes.data(), 8);
  if (len > bytes.size() - 8) fail("header length " + std::to_string(len) + " runs past the end of the file (truncated?)");
  if (too_deep_at(bytes.substr(8, len), kMaxJsonDepth)) {
    fail("the header nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  }
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes.begin() + 8, bytes.begin() + 8 + static_cast<std::ptrdiff_t>(len));
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("malformed header: ") + e.what());
  }
  // A header that parses but is not an object (found by tools/fuzz.sh checkpoint).
  if (!header.is_object()) fail("the header is not a JSON object");
  const size_t data_size = bytes.size() - 8 - len;
  TensorMap out;
  size_t covered = 0;
  for (auto it = header.begin(); it != header.end(); ++it) {
    if (it.key() == "__metadata__") continue;
    try {
      Tensor t;
      t.dtype = it.value().at("dtype").get<std::string>();
      const auto integers = [&](const char* key, auto zero) {
        std::vector<decltype(zero)> out;
        const nlohmann::json& list = it.value().at(key);
        if (!list.is_array()) fail("tensor '" + it.key() + "' has a " + key + " that is not a list");
        for (const auto& v : list) {
          const auto x = checked_integer<decltype(zero)>(v);
          if (!x) fail("tensor '" + it.key() + "' has a " + key + " entry that is not an integer in range");
          out.push_back(*x);
        }
        return out;
      };
      t.shape = integers("shape", int64_t{0});
      const std::vector<uint64_t> range = integers("data_offsets", uint64_t{0});
      if (dtype_size(t.dtype) == 0) fail("tensor '" + it.key() + "' has unsupported dtype " + t.dtype);
      // The element count, bounded by the data before it can overflow.
      uint64_t elements = 1;
      for (int64_t d : t.shape) {
        if (d < 0) fail("tensor '" + it.key() + "' has a negative dimension");
        if (d != 0 && elements > data_size / static_cast<uint64_t>(d)) fail("tensor '" + it.key() + "' is larger than the data");
        elements *= static_cast<uint64_t>(d);
      }
      if (range.size() != 2 || range[0] > range[1] || range[1] > data_size) {
        fail("tensor '" + it.key() + "' lies outside the data (truncated?)");
      }
      if (range[1] - range[0] != elements * dtype_size(t.dtype)) {
        fail("tensor '" + it.key() + "' has a byte range that does not match its shape");
      }
      const char* begin = bytes.data() + 8 + len + range[0];
      t.bytes.assign(begin, begin + (range[1] - range[0]));
      covered += range[1] - range[0];
      out[it.key()] = std::move(t);
    } catch (const nlohmann::json::exception& e) {
      fail("tensor '" + it.key() + "': " + e.what());
    }
  }
  if (covered != data_size) fail("the data section has " + std::to_string(data_size - covered) + " bytes no tensor uses");
  return out;
}

TensorMap read_safetensors(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_safetensors(s.str(), path);
}

}  // namespace parkrl
