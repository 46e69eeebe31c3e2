// Reading a whole text file; a file that cannot be opened or is larger than
// kMaxTextFileBytes is an InputError naming it ("path: cannot open file:
// <reason>"). Writing one atomically:
// the bytes go to a temporary name beside it, then a rename replaces the
// file, so that a reader never sees half of it and a failed write leaves
// the old file as it was.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace parkrl {

// The largest text input (YAML, XML, JSON): a lot of 500 m a side is a few
// MB of SUMO XML; a device such as /dev/zero meets the bound, not the memory.
inline constexpr size_t kMaxTextFileBytes = size_t{64} << 20;
std::string read_text_file(const std::string& path);

// An InputError naming the path when it cannot be written (a folder there,
// a file where a folder should be, no permission): the path was given.
void write_text_file_atomic(const std::string& path, const std::string& text);

// The same for files a library writes itself (PCL, OpenCV): `write` fills
// the temporary path it is given, whose name ends in `suffix` (libraries
// that pick the format by the extension pick right), then a rename replaces
// `path`. Whatever `write` throws, the temporary is removed first.
void write_file_atomic(const std::string& path, const std::function<void(const std::string& tmp_path)>& write,
                       const std::string& suffix = "");

}  // namespace parkrl
