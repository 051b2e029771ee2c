#pragma once
// Real-time set-up the configuration asks for: a thread's SCHED_FIFO priority and CPU set, and
// mlockall. Each is optional; a refusal (no CAP_SYS_NICE or RLIMIT_RTPRIO, no CAP_IPC_LOCK or
// RLIMIT_MEMLOCK, a CPU that does not exist) comes back as a warning to log, and the daemon runs
// on without it.

#include <string>
#include <vector>

#include "daemon/config/runtime_config.hpp"
#include "drivers/io/worker_thread.hpp"

namespace lrodom::daemon {

// Applies `config` to a running thread; returns one warning per refused setting, naming the
// thread and the reason.
std::vector<std::string> apply_thread_config(drivers::io::WorkerThread& thread,
                                             const ThreadConfig& config);

// mlockall(MCL_CURRENT | MCL_FUTURE); the warning when refused, else empty.
std::string lock_memory();

}  // namespace lrodom::daemon
