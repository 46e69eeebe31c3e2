// The command line: parkrl's whole command tree (every subcommand's flags,
// their types and the range checks each command runs once its flags are
// parsed), without running the command. The input is the argument list,
// one argument per line. CLI11's refusal (a ParseError, exit status 2 in
// parkrl's main) and an InputError are the expected outcomes; an
// exception of any other type is a finding (std::stoi's, once).
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "cli/app.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args;
  std::string arg;
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      args.push_back(arg);
      arg.clear();
    } else {
      arg.push_back(static_cast<char>(data[i]));
    }
  }
  if (!arg.empty()) args.push_back(arg);
  parkrl::fuzz::expect_input_errors_only([&] {
    parkrl::CliApp cli;
    try {
      cli.parse(args);
    } catch (const CLI::ParseError&) {
      // refused by CLI11, with its message: exit status 2
    }
  });
  return 0;
}
