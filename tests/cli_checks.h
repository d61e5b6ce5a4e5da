// What the tests of the strad program's reference, sweep and compare commands check on every
// run: success, or bad input (exit 2) with one error line naming the file or flag.
#pragma once

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support.h"

namespace strad::test {

inline std::string quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

inline nlohmann::json readJson(const std::filesystem::path& path) {
  return nlohmann::json::parse(readFile(path));
}

inline Run requireSuccess(const std::string& arguments, const TempDir& dir) {
  const Run run = runStrad(arguments, dir);
  INFO("strad " << arguments << "\nstderr: " << run.err);
  REQUIRE(run.exitCode == 0);
  return run;
}

// Exit 2 with one line on stderr, "error: " then `named` (a file, FILE:/pointer or a flag).
inline Run requireBadInput(const std::string& arguments, const std::string& named,
                           const TempDir& dir) {
  const Run run = runStrad(arguments, dir);
  INFO("strad " << arguments << "\nstderr: " << run.err);
  REQUIRE(run.exitCode == 2);
  CHECK(run.errLines() == 1);
  CHECK(run.err.find("error: " + named) == 0);
  return run;
}

}  // namespace strad::test
