#include "cli/atomic_dir.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.h"
#include "core/stale_files.h"

namespace parkrl {

namespace fs = std::filesystem;

namespace {

// Staging folders to remove if SIGTERM, SIGINT, SIGHUP, SIGQUIT or SIGPIPE
// (`parkrl drive ... | head -1`) ends the process.
// A signal handler may only call async-signal-safe functions (POSIX.1-2017,
// 2.4.3): execve, waitpid, sigaction and raise are; recursive removal with
// the C++ library is not. So the handler runs `rm -rf` on each registered
// folder, then dies of the signal as it would have. The child is made by
// the clone system call itself, not glibc's fork(): fork takes malloc's
// locks and runs the atfork handlers, and a signal that arrives while the
// process is inside malloc then waits forever on a lock it holds (seen in
// `generate` killed under load). The handled signals are blocked while the
// handler runs, so a second one cannot interrupt it.
constexpr int kMaxStaged = 4;
std::array<std::atomic<const char*>, kMaxStaged> g_staged{};
std::once_flag g_handlers_installed;

void remove_staged_and_die(int sig) {
  for (auto& slot : g_staged) {
    const char* path = slot.load();
    if (path == nullptr) continue;
    const pid_t child = static_cast<pid_t>(syscall(SYS_clone, SIGCHLD, nullptr, nullptr, nullptr, nullptr));
    if (child == 0) {
      char rm[] = "/bin/rm", flags[] = "-rf", end_of_options[] = "--";
      char* const argv[] = {rm, flags, end_of_options, const_cast<char*>(path), nullptr};
      char* const envp[] = {nullptr};
      execve(rm, argv, envp);
      _exit(127);
    }
    if (child > 0) {
      int status = 0;
      while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  raise(sig);
}

constexpr std::array<int, 5> kHandledSignals{SIGTERM, SIGINT, SIGHUP, SIGQUIT, SIGPIPE};

void install_handlers() {
  std::call_once(g_handlers_installed, [] {
    sigset_t all_handled;
    sigemptyset(&all_handled);
    for (int sig : kHandledSignals) sigaddset(&all_handled, sig);
    for (int sig : kHandledSignals) {
      struct sigaction old {};
      sigaction(sig, nullptr, &old);
      if (old.sa_handler == SIG_IGN) continue;  // nohup: keep ignoring
      struct sigaction act {};
      act.sa_handler = remove_staged_and_die;
      act.sa_mask = all_handled;
      sigaction(sig, &act, nullptr);
    }
  });
}

void register_staged(const char* path) {
  for (auto& slot : g_staged) {
    const char* expected = nullptr;
    if (slot.compare_exchange_strong(expected, path)) return;
  }
  // More staged folders at once than slots: the sweep below still removes it later.
}

void unregister_staged(const char* path) {
  for (auto& slot : g_staged) {
    const char* expected = path;
    slot.compare_exchange_strong(expected, nullptr);
  }
}

// Removes `.NAME.tmp-PID` (and `.NAME.tmp-PID.old`) siblings left by a
// process that no longer runs (SIGKILL gives no chance to clean up).
void sweep_stale(const fs::path& parent, const std::string& name) {
  const std::string prefix = "." + name + ".tmp-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::optional<pid_t> pid = pid_in_name(entry.path().filename().string(), prefix, {"", ".old"});
    if (!pid || !left_by_dead_process(*pid)) continue;
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

}  // namespace

StagedDir::StagedDir(fs::path final_dir, bool replace) : final_(std::move(final_dir)), replace_(replace) {
  if (fs::exists(final_) && !replace_) {
    throw InputError(final_.string() + ": already exists; choose another --out or pass --overwrite");
  }
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  fs::create_directories(parent);
  sweep_stale(parent, final_.filename().string());
  staging_ = parent / ("." + final_.filename().string() + ".tmp-" + std::to_string(getpid()));
  staging_text_ = staging_.string();
  fs::remove_all(staging_);
  install_handlers();
  register_staged(staging_text_.c_str());
  fs::create_directory(staging_);
}

StagedDir::~StagedDir() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
  unregister_staged(staging_text_.c_str());
}

void StagedDir::commit() {
  if (fs::exists(final_)) {
    // Move the old folder aside first, so a failure leaves one of the two whole.
    const fs::path old = staging_.string() + ".old";
    fs::rename(final_, old);
    fs::rename(staging_, final_);
    fs::remove_all(old);
  } else {
    fs::rename(staging_, final_);
  }
  committed_ = true;
  unregister_staged(staging_text_.c_str());
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace parkrl
