#include "core/text_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace parkrl {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, std::string("cannot open file: ") + std::strerror(errno));
  // In chunks, so that a device or a pipe (/dev/zero) meets the bound too.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof(chunk)) || in.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxTextFileBytes) {
      throw_input_error(path, 0, "larger than " + std::to_string(kMaxTextFileBytes >> 20) +
                                     " MiB, the bound of a text input (docs/input_limits.md)");
    }
  }
  if (in.bad()) throw_input_error(path, 0, std::string("cannot read file: ") + std::strerror(errno));
  return text;
}

void write_file_atomic(const std::string& path, const std::function<void(const std::string& tmp_path)>& write,
                       const std::string& suffix) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + suffix;
  try {
    write(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot replace file: " + why);
  }
}

void write_text_file_atomic(const std::string& path, const std::string& text) {
  write_file_atomic(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw InputError(path + ": cannot write file: " + std::strerror(errno));
  });
}

}  // namespace parkrl
