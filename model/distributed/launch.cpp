#include "model/distributed/launch.h"

#include <fcntl.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "base/user_error.h"

extern char** environ;

namespace modescope {

namespace {

// The signal handler's only channel: Ctrl-Cs sent to this process alone (kill), which
// the ranks did not get; a terminal's Ctrl-C (from the kernel) reached them already.
volatile std::sig_atomic_t g_interrupts = 0;
void CountInterrupt(int, siginfo_t* info, void*) {
  if (info->si_code == SI_USER || info->si_code == SI_QUEUE) g_interrupts = g_interrupts + 1;
}

std::string HowItEnded(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "stopped";
}

}  // namespace

int LaunchLocalRanks(const std::vector<std::string>& args, int nproc) {
  namespace fs = std::filesystem;
  CheckUser(nproc >= 1, "--nproc: expected at least 1, got " + std::to_string(nproc));
  char dir_template[] = "/tmp/modescope-ranks-XXXXXX";
  CheckUser(mkdtemp(dir_template) != nullptr, "--nproc: cannot make a temporary folder under /tmp");
  const std::string store_file = std::string(dir_template) + "/store";
  const std::string exe = fs::read_symlink("/proc/self/exe").string();

  // Ctrl-C from a terminal reaches the ranks too (one process group); one sent to
  // this process alone is passed on, so every rank stops at the same step.
  struct sigaction on_int {}, old_int {};
  on_int.sa_sigaction = CountInterrupt;
  on_int.sa_flags = SA_SIGINFO;
  sigaction(SIGINT, &on_int, &old_int);

  std::vector<pid_t> pids;
  for (int r = 0; r < nproc; ++r) {
    std::vector<std::string> argv_s{exe};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    argv_s.insert(argv_s.end(), {"--rank", std::to_string(r), "--store-file", store_file});
    std::vector<char*> argv_c;
    for (auto& a : argv_s) argv_c.push_back(a.data());
    argv_c.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv_c.data(), environ) != 0) {
      for (pid_t p : pids) kill(p, SIGTERM);
      for (pid_t p : pids) waitpid(p, nullptr, 0);
      fs::remove_all(dir_template);
      throw UserError("--nproc: cannot start rank " + std::to_string(r) + " (" + exe + ")");
    }
    pids.push_back(pid);
  }

  std::string failure;
  int running = nproc, passed_on = 0;
  bool terminated = false;
  std::chrono::steady_clock::time_point first_failure_at;
  while (running > 0) {
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done > 0) {
      --running;
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (!ok && failure.empty()) {
        for (int r = 0; r < nproc; ++r)
          if (pids[r] == done) failure = "rank " + std::to_string(r) + " " + HowItEnded(status);
        first_failure_at = std::chrono::steady_clock::now();
      }
      for (pid_t& p : pids)
        if (p == done) p = 0;
      continue;
    }
    while (passed_on < g_interrupts) {
      for (pid_t p : pids)
        if (p > 0) kill(p, SIGINT);
      ++passed_on;
    }
    // The others see the lost peer at their next collective; one still running after that hangs.
    if (!failure.empty() && !terminated && std::chrono::steady_clock::now() - first_failure_at > std::chrono::seconds(10)) {
      for (pid_t p : pids)
        if (p > 0) kill(p, SIGKILL);  // SIGTERM would only ask it to stop at its next batch
      terminated = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  sigaction(SIGINT, &old_int, nullptr);
  std::error_code ec;
  fs::remove_all(dir_template, ec);
  CheckUser(failure.empty(), "--nproc " + std::to_string(nproc) + ": " + failure +
                                 "; the run stopped (each rank's own error is above)");
  return 0;
}

int RunProgram(const std::string& exe, const std::vector<std::string>& args, const std::string& output,
               bool keep_stderr) {
  std::vector<std::string> argv_s{exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv_c;
  for (auto& a : argv_s) argv_c.push_back(a.data());
  argv_c.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  if (!output.empty()) {
    posix_spawn_file_actions_addopen(&files, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (!keep_stderr) posix_spawn_file_actions_adddup2(&files, 1, 2);
  }
  pid_t pid = 0;
  const int started = posix_spawn(&pid, exe.c_str(), &files, nullptr, argv_c.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  CheckUser(started == 0, "cannot start " + exe + ": " + std::strerror(started));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

int RunSelf(const std::vector<std::string>& args, const std::string& output, bool keep_stderr) {
  return RunProgram(std::filesystem::read_symlink("/proc/self/exe").string(), args, output, keep_stderr);
}

}  // namespace modescope
