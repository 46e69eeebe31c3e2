#include "core/stale_files.h"

#include <cerrno>
#include <csignal>

#include <unistd.h>

namespace parkrl {

std::optional<pid_t> pid_in_name(const std::string& file, const std::string& prefix,
                                 std::initializer_list<const char*> suffixes) {
  if (file.rfind(prefix, 0) != 0) return std::nullopt;
  const std::string rest = file.substr(prefix.size());
  const size_t digits = rest.find_first_not_of("0123456789");
  const size_t n = digits == std::string::npos ? rest.size() : digits;
  if (n == 0 || n > 9) return std::nullopt;  // 9 digits fit a pid_t
  const std::string tail = rest.substr(n);
  for (const char* s : suffixes) {
    if (tail == s) return static_cast<pid_t>(std::stol(rest.substr(0, n)));
  }
  return std::nullopt;
}

bool left_by_dead_process(pid_t pid) { return pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH; }

}  // namespace parkrl
