#include "core/evolution/thread_priority.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>

namespace gac::evolution {

bool lowerCurrentThreadPriority(int increment) {
  // On Linux, PRIO_PROCESS with a thread id changes that thread only.
  const auto thread_id = static_cast<id_t>(gettid());
  errno = 0;
  const int current = getpriority(PRIO_PROCESS, thread_id);
  if (current == -1 && errno != 0) return false;
  return setpriority(PRIO_PROCESS, thread_id, current + increment) == 0;
}

}  // namespace gac::evolution
