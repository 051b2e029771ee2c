#include "daemon/runtime/thread_setup.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace lrodom::daemon {

std::vector<std::string> apply_thread_config(drivers::io::WorkerThread& worker,
                                             const ThreadConfig& config) {
  std::vector<std::string> warnings;
  const pthread_t thread = worker.native_handle();
  const std::string& name = worker.name();
  if (config.priority > 0) {
    sched_param param{};
    param.sched_priority = config.priority;
    // pthread_* return the error number rather than setting errno.
    if (const int e = pthread_setschedparam(thread, SCHED_FIFO, &param); e != 0) {
      warnings.push_back(name + ": SCHED_FIFO priority " + std::to_string(config.priority) +
                         " refused (" + std::strerror(e) +
                         "): it runs on the normal scheduler (grant CAP_SYS_NICE or "
                         "LimitRTPRIO)");
    }
  }
  if (!config.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (const int cpu : config.cpus) CPU_SET(cpu, &set);
    if (const int e = pthread_setaffinity_np(thread, sizeof set, &set); e != 0) {
      std::string list;
      for (const int cpu : config.cpus) list += (list.empty() ? "" : ", ") + std::to_string(cpu);
      warnings.push_back(name + ": CPU set [" + list + "] refused (" + std::strerror(e) +
                         "): it may run on any CPU");
    }
  }
  return warnings;
}

std::string lock_memory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return {};
  return std::string("mlockall refused (") + std::strerror(errno) +
         "): pages may fault in later (grant CAP_IPC_LOCK or LimitMEMLOCK=infinity)";
}

}  // namespace lrodom::daemon
