#include "core/common/thread_role.h"

#include <string>

#if defined(__linux__)
#include <pthread.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace cicerone::threads {

int niceIncrementFor(Role role) {
  switch (role) {
    case Role::Safety:
    case Role::Sensor: return 0;
    case Role::Mapping: return 5;
    case Role::Background: return 10;
  }
  return 0;
}

void setCurrentThreadRole(Role role, const char* name) {
#if defined(__linux__)
  // Linux thread names are at most 15 characters.
  pthread_setname_np(pthread_self(), std::string(name).substr(0, 15).c_str());
  // On Linux, nice applies per thread (a thread is a task with its own id).
  const int increment = niceIncrementFor(role);
  if (increment > 0) {
    const auto tid = static_cast<id_t>(syscall(SYS_gettid));
    const int current = getpriority(PRIO_PROCESS, tid);
    setpriority(PRIO_PROCESS, tid, current + increment);
  }
#else
  (void)role;
  (void)name;
#endif
}

}  // namespace cicerone::threads
