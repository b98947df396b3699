#pragma once
// Real-time mode of the LCM programs (--realtime): memory locked (mlockall), SCHED_FIFO at
// --rt-priority, pinned to --cpu. Each step that the process may not take (no CAP_SYS_NICE or
// RLIMIT_RTPRIO, RLIMIT_MEMLOCK too small, a CPU not in the allowed set) prints one line saying
// why and the program runs on without it. Call apply_realtime() before the LCM instance is
// created, so that LCM's receive thread inherits the policy and the affinity.

#include <CLI/CLI.hpp>

namespace vfo::cli {

struct RealtimeOptions {
  bool enabled = false;
  int priority = 50;  // SCHED_FIFO priority [1, 99]
  int cpu = -1;       // −1: not pinned
};

/// Adds --realtime, --rt-priority and --cpu (the latter two need --realtime).
void add_realtime_options(CLI::App& app, RealtimeOptions& options);

/// Applies `options` if enabled: one line on stderr per step that failed, one line "real-time:
/// ..." naming what holds. Returns the number of failed steps (0 when not enabled).
int apply_realtime(const RealtimeOptions& options, const char* program);

}  // namespace vfo::cli
