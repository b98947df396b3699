#include "realtime.hpp"

#include <dirent.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace vfo::cli {

namespace {

/// The soft limit of `resource`: "unlimited", or the value divided by `unit`.
std::string limit_text(int resource, unsigned long long unit = 1) {
  rlimit rl{};
  if (getrlimit(resource, &rl) != 0) return "?";
  if (rl.rlim_cur == RLIM_INFINITY) return "unlimited";
  return std::to_string(static_cast<unsigned long long>(rl.rlim_cur) / unit);
}

/// The thread ids of this process (LCM's receive thread may already run): the scheduling policy
/// and the affinity are per thread.
std::vector<pid_t> threads() {
  std::vector<pid_t> ids;
  if (DIR* d = opendir("/proc/self/task")) {
    while (const dirent* e = readdir(d)) {
      if (e->d_name[0] != '.') ids.push_back(static_cast<pid_t>(std::atoi(e->d_name)));
    }
    closedir(d);
  }
  if (ids.empty()) ids.push_back(0);  // no /proc: this thread
  return ids;
}

/// Applies `f(tid)` to every thread; 0 or the first errno.
template <typename F>
int for_threads(F f) {
  for (const pid_t tid : threads()) {
    if (f(tid) != 0) return errno;
  }
  return 0;
}

}  // namespace

void add_realtime_options(CLI::App& app, RealtimeOptions& options) {
  auto* flag = app.add_flag("--realtime", options.enabled,
                            "lock memory (mlockall), run SCHED_FIFO at --rt-priority, pin to --cpu; "
                            "a step not permitted is reported and skipped");
  app.add_option("--rt-priority", options.priority, "SCHED_FIFO priority with --realtime [1, 99]")
      ->check(CLI::Range(1, 99))
      ->needs(flag)
      ->capture_default_str();
  app.add_option("--cpu", options.cpu, "with --realtime: pin the process to this CPU (default: not pinned)")
      ->check(CLI::Range(0, CPU_SETSIZE - 1))
      ->needs(flag);
}

int apply_realtime(const RealtimeOptions& options, const char* program) {
  if (!options.enabled) return 0;
  int failed = 0;
  std::string held;
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    held += "memory locked";
  } else {
    const int e = errno;
    std::fprintf(stderr,
                 "[%s] real-time: mlockall(MCL_CURRENT|MCL_FUTURE) failed: %s (RLIMIT_MEMLOCK %s KiB, "
                 "needs CAP_IPC_LOCK or a larger limit); memory not locked\n",
                 program, std::strerror(e), limit_text(RLIMIT_MEMLOCK, 1024).c_str());
    ++failed;
  }
  sched_param sp{};
  sp.sched_priority = options.priority;
  if (const int e = for_threads([&](pid_t tid) { return sched_setscheduler(tid, SCHED_FIFO, &sp); }); e == 0) {
    held += std::string(held.empty() ? "" : ", ") + "SCHED_FIFO " + std::to_string(options.priority);
  } else {
    std::fprintf(stderr,
                 "[%s] real-time: SCHED_FIFO priority %d not set: %s (needs CAP_SYS_NICE or RLIMIT_RTPRIO "
                 ">= %d, it is %s); normal scheduling\n",
                 program, options.priority, std::strerror(e), options.priority,
                 limit_text(RLIMIT_RTPRIO).c_str());
    ++failed;
  }
  if (options.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(options.cpu, &set);
    if (const int e = for_threads([&](pid_t tid) { return sched_setaffinity(tid, sizeof set, &set); }); e == 0) {
      held += std::string(held.empty() ? "" : ", ") + "pinned to CPU " + std::to_string(options.cpu);
    } else {
      std::fprintf(stderr, "[%s] real-time: pinning to CPU %d failed: %s (CPU not present or not allowed); not pinned\n",
                   program, options.cpu, std::strerror(e));
      ++failed;
    }
  }
  std::fprintf(stderr, "[%s] real-time: %s\n", program, held.empty() ? "nothing applied" : held.c_str());
  return failed;
}

}  // namespace vfo::cli
