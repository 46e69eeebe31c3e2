// parkrl: parse flags, call the library, print, return a status
// (0 ok, 2 bad input, 1 internal failure).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include "cli/app.h"
#include "core/error.h"
#include "trainer/rl/communicator.h"

namespace {

// "afile/sub: cannot create directories: Not a directory" from the
// library's "filesystem error: cannot create directories: Not a directory [afile/sub]".
std::string filesystem_message(const std::filesystem::filesystem_error& e) {
  std::string what = e.what();
  const std::string prefix = "filesystem error: ";
  if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
  const size_t bracket = what.find(" [");
  if (bracket != std::string::npos) what.erase(bracket);
  return e.path1().empty() ? what : e.path1().string() + ": " + what;
}

}  // namespace

int main(int argc, char** argv) {
  parkrl::CliApp cli;
  if (argc == 1) {  // no subcommand: say which there are
    std::cerr << cli.app().help();
    return 2;
  }
  try {
    try {
      cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      const int code = cli.app().exit(e);
      return code == 0 ? 0 : 2;
    }
    return cli.run();
  } catch (const parkrl::SharedInputError& e) {
    // Every rank of an MPI job has it; rank 0 says it.
    if (parkrl::process_communicator().root()) std::cerr << "parkrl: error: " << e.what() << "\n";
    return 2;
  } catch (const parkrl::InputError& e) {
    std::cerr << "parkrl: error: " << e.what() << "\n";
    parkrl::abort_job(2);  // under MPI: this rank alone may have it
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that cannot be made or written (a file where a
    // folder should be, no permission): bad input, named by its path.
    std::cerr << "parkrl: error: " << filesystem_message(e) << "\n";
    parkrl::abort_job(2);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "parkrl: internal error: " << e.what() << "\n";
    parkrl::abort_job(1);  // the other ranks would wait for this one forever
    return 1;
  }
}
