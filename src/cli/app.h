// parkrl's command tree: every subcommand with its flags, parsed apart
// from running, so that the flag parser can be fuzzed without doing a
// command's work (tests/fuzz/cli_flags_fuzz.cpp).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace CLI {
class App;
}

namespace parkrl {

class CliApp {
 public:
  CliApp();
  ~CliApp();
  CliApp(const CliApp&) = delete;
  CliApp& operator=(const CliApp&) = delete;

  CLI::App& app() { return *app_; }
  // The command line (argv[0] the program). Throws CLI::ParseError for what
  // CLI11 refuses (unknown flag, a value of the wrong type, --help) and
  // InputError for a flag value out of its range: each command checks its
  // flags once they are parsed, before any work (docs/input_limits.md).
  void parse(int argc, const char* const* argv);
  // The same, from the arguments after the program name, in order.
  void parse(std::vector<std::string> args);
  // Runs the parsed subcommand; its exit status.
  int run();

 private:
  std::unique_ptr<CLI::App> app_;
  std::map<CLI::App*, CommandRun> commands_;
};

}  // namespace parkrl
