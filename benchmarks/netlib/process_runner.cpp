#include "benchmarks/netlib/process_runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace discern::bench {
namespace {

using Clock = std::chrono::steady_clock;

/// Forks; in the child, stdout and stderr go to a pipe and `child` runs (it must not return
/// normally for exec-style use; if it returns, the child exits with its value).
ProcessResult runChild(const std::function<int()>& child, double timeout_seconds) {
  ProcessResult r;
  int fds[2];
  if (::pipe(fds) != 0) {
    r.output = std::string("pipe failed: ") + std::strerror(errno);
    return r;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    r.output = std::string("fork failed: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return r;
  }
  if (pid == 0) {
    ::setpgid(0, 0);  // own process group: a timeout kills the child and anything it started
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    int code = 70;
    try {
      code = child();
    } catch (...) {
      code = 70;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    ::_exit(code);
  }
  ::setpgid(pid, pid);
  ::close(fds[1]);
  r.started = true;

  const bool limited = std::isfinite(timeout_seconds) && timeout_seconds >= 0;
  char buffer[1 << 14];
  bool open = true;
  while (open) {
    int wait_ms = -1;
    if (limited) {
      const double left =
          timeout_seconds - std::chrono::duration<double>(Clock::now() - t0).count();
      if (left <= 0) {
        r.timed_out = true;
        break;
      }
      wait_ms = static_cast<int>(std::min(left * 1000.0 + 1.0, 60000.0));
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, wait_ms);
    if (ready < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (ready == 0) continue;
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n > 0) {
      r.output.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      open = false;
    }
  }
  if (r.timed_out) ::kill(-pid, SIGKILL);
  ::close(fds[0]);

  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!r.timed_out) ::kill(-pid, SIGKILL);  // leftovers of the group, if any
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace

ProcessResult runProgram(const std::vector<std::string>& argv, double timeout_seconds) {
  if (argv.empty()) return {};
  // Prepare argv before fork: the child only calls exec.
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  ProcessResult r = runChild(
      [&]() -> int {
        const int devnull = ::open("/dev/null", O_RDONLY);
        if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
        ::execvp(args[0], args.data());
        std::fprintf(stderr, "exec %s failed: %s\n", args[0], std::strerror(errno));
        return 127;
      },
      timeout_seconds);
  if (r.exit_code == 127) r.started = false;
  return r;
}

ProcessResult runForked(const std::function<void()>& body, double timeout_seconds) {
  return runChild(
      [&]() -> int {
        body();
        return 0;
      },
      timeout_seconds);
}

bool programExists(const std::string& name) {
  const ProcessResult r = runProgram({"sh", "-c", "command -v \"$0\"", name}, 10.0);
  return r.started && r.exit_code == 0;
}

}  // namespace discern::bench
