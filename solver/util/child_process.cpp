#include "solver/util/child_process.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "solver/util/error.h"
#include "solver/util/fd_io.h"

namespace strad {

namespace {

// The first byte a child writes says how it ended.
constexpr char kDone = 'd', kInput = 'i', kResource = 'r', kFailed = 'f';

// A child's whole message: its outcome, then the result or the error (an InputError's place,
// a zero byte, its text).
std::string childMessage(const std::function<std::string()>& work) {
  try {
    return kDone + work();
  } catch (const InputError& e) {
    return kInput + e.where() + '\0' + e.what();
  } catch (const ResourceError& e) {
    return kResource + std::string(e.what());
  } catch (const std::exception& e) {
    return kFailed + std::string(e.what());
  }
}

// One forked child: the pipe that tells it to start and the one it answers on.
struct Child {
  pid_t pid = -1;
  int start = -1, result = -1;
};

// Runs in the child: waits for its start (none when the parent gave up: it ends), works,
// answers and ends without the parent's exit handlers and static destructors.
[[noreturn]] void runChild(int start, int result, const std::function<std::string()>& work) {
  char go = 0;
  ssize_t n;
  while ((n = read(start, &go, 1)) < 0 && errno == EINTR) {
  }
  if (n != 1) _exit(1);
  _exit(writeAll(result, childMessage(work)) == 0 ? 0 : 1);
}

// The bytes of a child that answered, or the error it answered with, thrown.
std::string outcome(const std::string& message, int status) {
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || message.empty())
    throw std::runtime_error(
        WIFSIGNALED(status) ? "a child process ended by signal " + std::to_string(WTERMSIG(status))
                            : std::string("a child process ended without its result"));
  const std::string body = message.substr(1);
  switch (message[0]) {
    case kDone:
      return body;
    case kInput: {
      const size_t zero = body.find('\0');
      throw InputError(body.substr(0, zero), body.substr(zero + 1));
    }
    case kResource:
      throw ResourceError(body);
    default:
      throw std::runtime_error(body);
  }
}

}  // namespace

int waitForChild(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::vector<std::string> runInChildProcesses(
    const std::vector<std::function<std::string()>>& works) {
  std::vector<Child> children;
  const auto endAll = [&children](size_t from) {
    for (size_t i = from; i < children.size(); ++i) {
      close(children[i].start);  // its read sees the end: it exits
      close(children[i].result);
      waitForChild(children[i].pid);
    }
  };
  for (const auto& work : works) {
    int start[2], result[2];
    if (pipe(start) != 0 || pipe(result) != 0) {
      endAll(0);
      throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    }
    const pid_t pid = fork();
    if (pid == 0) {
      close(start[1]);
      close(result[0]);
      for (const Child& other : children) close(other.start), close(other.result);
      runChild(start[0], result[1], work);
    }
    close(start[0]);
    close(result[1]);
    if (pid < 0) {
      close(start[1]);
      close(result[0]);
      endAll(0);
      throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    }
    children.push_back({pid, start[1], result[0]});
  }
  std::vector<std::string> results;
  for (size_t i = 0; i < children.size(); ++i) {
    const Child& child = children[i];
    const bool started = writeAll(child.start, "g") == 0;
    close(child.start);
    const std::string message = started ? readToEnd(child.result) : std::string();
    close(child.result);
    const int status = waitForChild(child.pid);
    try {
      results.push_back(outcome(message, status));
    } catch (...) {
      endAll(i + 1);
      throw;
    }
  }
  return results;
}

}  // namespace strad
