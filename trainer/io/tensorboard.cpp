#include "trainer/io/tensorboard.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/text_file.h"
#include "trainer/io/crc32c.h"

namespace parkrl {

namespace {

// Protocol-buffer wire format: varint keys (field << 3 | wire type).
void put_varint(std::string* out, uint64_t v) {
  while (v >= 0x80) {
    out->push_back(static_cast<char>((v & 0x7F) | 0x80));
    v >>= 7;
  }
  out->push_back(static_cast<char>(v));
}
void put_key(std::string* out, int field, int wire) { put_varint(out, (static_cast<uint64_t>(field) << 3) | wire); }
void put_bytes(std::string* out, int field, const std::string& bytes) {
  put_key(out, field, 2);
  put_varint(out, bytes.size());
  out->append(bytes);
}
template <typename T>
void put_fixed(std::string* out, int field, T v) {
  put_key(out, field, sizeof(T) == 8 ? 1 : 5);
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out->append(b, sizeof(T));
}

double wall_time_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// tf.Event: wall_time = 1 (double), step = 2 (int64), file_version = 3
// (string), summary = 5 (Summary { value = 1 (Value { tag = 1, simple_value = 2 (float) }) }).
std::string event(int64_t step, const std::string* file_version, const std::string* tag, float value) {
  std::string e;
  put_fixed<double>(&e, 1, wall_time_s());
  put_key(&e, 2, 0);
  put_varint(&e, static_cast<uint64_t>(step));
  if (file_version != nullptr) put_bytes(&e, 3, *file_version);
  if (tag != nullptr) {
    std::string v;
    put_bytes(&v, 1, *tag);
    put_fixed<float>(&v, 2, value);
    std::string summary;
    put_bytes(&summary, 1, v);
    put_bytes(&e, 5, summary);
  }
  return e;
}

}  // namespace

namespace {

struct Record {
  std::string framed;  // length, its CRC, payload, its CRC: as in the file
  int64_t step = 0;
  std::string payload;
};

int64_t event_step(const std::string& payload);

// The records of an event file. With `keep_valid_prefix`, reading stops at
// the first damaged or cut-short record (a crash mid-write) instead of
// throwing.
std::vector<Record> read_records(const std::string& path, bool keep_valid_prefix) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<Record> out;
  char header[12];
  auto bad = [&](const std::string& what) {
    if (!keep_valid_prefix) throw std::runtime_error(path + ": " + what);
  };
  while (in.read(header, 12)) {
    uint64_t len;
    uint32_t len_crc;
    std::memcpy(&len, header, 8);
    std::memcpy(&len_crc, header + 8, 4);
    if (masked_crc32c(header, 8) != len_crc) {
      bad("bad length CRC");
      break;
    }
    std::string payload(len, '\0');
    uint32_t data_crc;
    if (!in.read(payload.data(), static_cast<std::streamsize>(len)) || !in.read(reinterpret_cast<char*>(&data_crc), 4)) {
      bad("truncated record");
      break;
    }
    if (masked_crc32c(payload.data(), payload.size()) != data_crc) {
      bad("bad data CRC");
      break;
    }
    Record r;
    r.framed.assign(header, 12);
    r.framed += payload;
    r.framed.append(reinterpret_cast<const char*>(&data_crc), 4);
    r.step = event_step(payload);
    r.payload = std::move(payload);
    out.push_back(std::move(r));
  }
  return out;
}

// The newest parkrl event file in `dir`, or "" if there is none.
std::string latest_event_file(const std::string& dir) {
  std::string best;
  long long best_time = -1;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string prefix = "events.out.tfevents.", suffix = ".parkrl";
    if (name.rfind(prefix, 0) != 0 || name.size() <= prefix.size() + suffix.size() ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    const std::string stamp = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (stamp.empty() || !std::all_of(stamp.begin(), stamp.end(), [](char c) { return c >= '0' && c <= '9'; })) continue;
    const long long t = std::stoll(stamp);
    if (t > best_time) best_time = t, best = entry.path().string();
  }
  return best;
}

}  // namespace

TensorBoardWriter::TensorBoardWriter(const std::string& dir) {
  const auto now = std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch());
  path_ = dir + "/events.out.tfevents." + std::to_string(now.count()) + ".parkrl";
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + path_);
  const std::string version = "brain.Event:2";
  write_record(event(0, &version, nullptr, 0.0f));
}

TensorBoardWriter::TensorBoardWriter(const std::string& dir, int64_t resume_step) {
  path_ = latest_event_file(dir);
  if (path_.empty()) {
    *this = TensorBoardWriter(dir);
    return;
  }
  // Keep what the checkpoint covers, as progress.csv does: the records up to
  // its step, and not a record cut short by the crash that made the resume.
  std::string kept;
  for (const Record& r : read_records(path_, true)) {
    if (r.step <= resume_step) kept += r.framed;
  }
  write_text_file_atomic(path_, kept);  // bytes, written as they are
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) throw std::runtime_error("cannot write " + path_);
}

void TensorBoardWriter::scalar(const std::string& tag, double value, int64_t step) {
  write_record(event(step, nullptr, &tag, static_cast<float>(value)));
}

// TFRecord: uint64 length, uint32 masked crc(length), data, uint32 masked crc(data).
void TensorBoardWriter::write_record(const std::string& payload) {
  const uint64_t len = payload.size();
  char header[12];
  std::memcpy(header, &len, 8);
  const uint32_t len_crc = masked_crc32c(header, 8);
  std::memcpy(header + 8, &len_crc, 4);
  const uint32_t data_crc = masked_crc32c(payload.data(), payload.size());
  out_.write(header, 12);
  out_.write(payload.data(), static_cast<std::streamsize>(payload.size()));
  out_.write(reinterpret_cast<const char*>(&data_crc), 4);
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + path_);
}

namespace {

struct Reader {
  const std::string& s;
  size_t pos = 0;
  size_t end;
  uint64_t varint() {
    uint64_t v = 0;
    for (int shift = 0; pos < end && shift < 64; shift += 7) {
      const auto b = static_cast<uint8_t>(s[pos++]);
      v |= static_cast<uint64_t>(b & 0x7F) << shift;
      if ((b & 0x80) == 0) return v;
    }
    throw std::runtime_error("bad varint");
  }
};

// Walks one message, calling f(field, wire, reader) for each field.
template <typename F>
void walk(const std::string& msg, F&& f) {
  Reader r{msg, 0, msg.size()};
  while (r.pos < r.end) {
    const uint64_t key = r.varint();
    f(static_cast<int>(key >> 3), static_cast<int>(key & 7), r);
  }
}

std::string take_bytes(Reader& r) {
  const uint64_t n = r.varint();
  if (r.pos + n > r.end) throw std::runtime_error("bad length");
  std::string out = r.s.substr(r.pos, n);
  r.pos += n;
  return out;
}

void skip(int wire, Reader& r) {
  if (wire == 0) r.varint();
  else if (wire == 1) r.pos += 8;
  else if (wire == 5) r.pos += 4;
  else if (wire == 2) take_bytes(r);
  else throw std::runtime_error("bad wire type");
}

}  // namespace

namespace {

int64_t event_step(const std::string& payload) {
  int64_t step = 0;
  walk(payload, [&](int field, int wire, Reader& r) {
    if (field == 2 && wire == 0) {
      step = static_cast<int64_t>(r.varint());
    } else {
      skip(wire, r);
    }
  });
  return step;
}

}  // namespace

std::vector<ScalarEvent> read_tensorboard_scalars(const std::string& path) {
  std::vector<ScalarEvent> out;
  for (const Record& rec : read_records(path, false)) {
    const std::string& payload = rec.payload;
    std::vector<ScalarEvent> values;
    walk(payload, [&](int field, int wire, Reader& r) {
      if (field == 5 && wire == 2) {
        walk(take_bytes(r), [&](int f2, int w2, Reader& r2) {
          if (f2 != 1 || w2 != 2) return skip(w2, r2);
          ScalarEvent ev{"", 0.0, 0};
          walk(take_bytes(r2), [&](int f3, int w3, Reader& r3) {
            if (f3 == 1 && w3 == 2) {
              ev.tag = take_bytes(r3);
            } else if (f3 == 2 && w3 == 5) {
              float v;
              std::memcpy(&v, r3.s.data() + r3.pos, 4);
              r3.pos += 4;
              ev.value = v;
            } else {
              skip(w3, r3);
            }
          });
          values.push_back(ev);
        });
      } else {
        skip(wire, r);
      }
    });
    for (ScalarEvent& v : values) {
      v.step = rec.step;
      out.push_back(v);
    }
  }
  return out;
}

}  // namespace parkrl
