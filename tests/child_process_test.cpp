// runInChildProcesses (solver/util/child_process.h): results in order, errors carried over by
// kind, a child that dies, and what it is for: each child's peak resident set is its own.
#include "solver/util/child_process.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <string>

#include "solver/util/error.h"

using namespace strad;

namespace {

// This process's peak resident set (VmHWM), in bytes.
uint64_t peakResident() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  return 0;
}

}  // namespace

TEST_CASE("child processes: results in order, each peak its own", "[child-process]") {
  constexpr size_t kBig = 200u << 20;
  const uint64_t before = peakResident();
  REQUIRE(before > 0);
  const std::vector<std::string> results = runInChildProcesses({
      [] {
        std::string big(kBig, 'x');  // written, so resident
        return std::to_string(peakResident()) + (big[kBig / 2] == 'x' ? "" : "?");
      },
      [] { return std::to_string(peakResident()); },
      [] { return std::string("third\0with a zero", 17); },
  });
  REQUIRE(results.size() == 3);
  CHECK(std::stoull(results[0]) >= kBig);
  // The second child was forked before the first ran: it never held the first one's 200 MB.
  CHECK(std::stoull(results[1]) < before + kBig / 4);
  CHECK(results[2] == std::string("third\0with a zero", 17));
  CHECK(peakResident() < before + kBig / 4);  // nor did this process
}

TEST_CASE("child processes: errors come back by kind, a dead child is an internal error",
          "[child-process]") {
  int ran = 0;
  const auto second = [&ran] {
    ++ran;
    return std::string("never");
  };
  try {
    runInChildProcesses(
        {[]() -> std::string { throw InputError("scene.json:/objects", "bad"); }, second});
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.where() == "scene.json:/objects");
    CHECK(std::string(e.what()) == "bad");
  }
  CHECK_THROWS_WITH(runInChildProcesses({[]() -> std::string { throw ResourceError("cap"); }}),
                    "cap");
  CHECK_THROWS_AS(runInChildProcesses({[]() -> std::string { throw ResourceError("cap"); }}),
                  ResourceError);
  CHECK_THROWS_WITH(runInChildProcesses({[]() -> std::string { _exit(7); }}),
                    "a child process ended without its result");
  CHECK(ran == 0);  // work runs in the children, never here
}
