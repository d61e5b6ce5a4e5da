// Work done in child processes, so that what each allocates, and its peak resident set, are its
// own: `strad bench` solves each mode in one, so that space-time's peak does not sit on the heap
// frame by frame left behind.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace strad {

// Forks one child per piece of work, all at once, so that each starts from this process as it
// is now; then runs them one at a time, in order, each child waiting for the one before to end,
// and returns the bytes each returned. A child's InputError and ResourceError are thrown again
// here, with their messages, after the children not yet run are ended; any other failure, or a
// child that dies, throws std::runtime_error (an internal error). The process must not have
// started worker threads (TBB's, Embree's) before: a child of fork has only the forking thread.
std::vector<std::string> runInChildProcesses(
    const std::vector<std::function<std::string()>>& works);

// Waits for child `pid` to end, through interrupts; returns its wait status (waitpid's).
int waitForChild(pid_t pid);

}  // namespace strad
