#include "fusion/viewer/thread_stack.h"

#include <dlfcn.h>
#include <pthread.h>

#include <algorithm>

/// Interposes glibc's pthread_attr_setstacksize (see thread_stack.h): the executable's
/// definition wins over libc's for every shared library, civetweb's included.
extern "C" int pthread_attr_setstacksize(pthread_attr_t* attr, size_t size) {
  using Function = int (*)(pthread_attr_t*, size_t);
  static const auto libc = reinterpret_cast<Function>(dlsym(RTLD_NEXT, "pthread_attr_setstacksize"));
  return libc(attr, std::max(size, tcap::viewer::kMinThreadStack));
}

namespace tcap::viewer {

bool ThreadStackRaised() {
  pthread_attr_t attr;
  if (pthread_attr_init(&attr) != 0) return false;
  size_t size = 0;
  const bool raised = pthread_attr_setstacksize(&attr, 100 * 1024) == 0 &&
                      pthread_attr_getstacksize(&attr, &size) == 0 && size >= kMinThreadStack;
  pthread_attr_destroy(&attr);
  return raised;
}

}  // namespace tcap::viewer
