// The hidden folders a process keeps beside an output until it is done
// (".NAME.tmp-PID" staging folders, ".NAME.replaced-PID" runs set aside):
// which process left one, and whether that process is gone, so that the
// next run can clean up after one that was killed outright.
#pragma once

#include <sys/types.h>

#include <initializer_list>
#include <optional>
#include <string>

namespace parkrl {

// The PID in `file` when it reads `prefix`, then 1 to 9 digits, then one of
// `suffixes` ("" for nothing after the digits); else nothing.
std::optional<pid_t> pid_in_name(const std::string& file, const std::string& prefix,
                                 std::initializer_list<const char*> suffixes);

// Whether no process has `pid` (and it is not this one): what it left is
// nobody's. A PID another user holds counts as alive (not ours to judge).
bool left_by_dead_process(pid_t pid);

}  // namespace parkrl
