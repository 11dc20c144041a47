#pragma once
/// @file Debian's civetweb 1.15 starts its worker threads with a fixed 100 KiB stack
/// (USE_STACK_SIZE), and glibc carves every thread's static TLS out of the requested stack:
/// in a process linking Ceres (glog, METIS: ~60 KiB of TLS) the workers overflow their stack
/// on their first response. thread_stack.cc interposes pthread_attr_setstacksize so that no
/// thread of the process gets less than kMinThreadStack.

#include <cstddef>

namespace tcap::viewer {

/// The least stack a thread of the process is started with when its creator asks for a size.
inline constexpr size_t kMinThreadStack = size_t{1} << 20;

/// Whether the interposition is in effect (a requested 100 KiB stack becomes kMinThreadStack).
/// ViewerServer checks it before starting civetweb, which also links this file in.
bool ThreadStackRaised();

}  // namespace tcap::viewer
