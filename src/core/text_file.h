// Reading a whole text file; a file that cannot be opened is an InputError
// naming it ("path: cannot open file: <reason>").
#pragma once

#include <string>

namespace parkrl {

std::string read_text_file(const std::string& path);

}  // namespace parkrl
