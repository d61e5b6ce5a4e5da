// What the tests share: temporary folders, files, the built-in scenes and solves of them.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "solver/hr/mode.h"
#include "solver/hr/settings.h"
#include "solver/scene/scene_loader.h"

namespace strad {

// For Catch2's messages: a mode by its contract name.
inline std::ostream& operator<<(std::ostream& out, Mode mode) {
  return out << modeName(mode);
}

}  // namespace strad

namespace strad::test {

// Default settings under the constant time basis, for an oracle made by hand: it reads the
// basis, which only resolveSettings chooses otherwise.
inline SolverSettings constantBasisSettings() {
  SolverSettings settings;
  settings.timeBasis = TimeBasis::Constant;
  return settings;
}

// A fresh directory per test case, removed at the end.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("strad-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

inline void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A file under the repository's scenes/ ("analytic/furnace-0.5.json").
inline std::string sceneFile(const std::string& relative) {
  return std::string(STRAD_SOURCE_DIR) + "/scenes/" + relative;
}

inline Scene analyticScene(const std::string& name) {
  return loadScene(sceneFile("analytic/" + name + ".json"));
}

// What a run of the strad program did.
struct Run {
  int exitCode = -1;
  std::string out, err;
  int errLines() const {
    int lines = 0;
    for (char c : err) lines += c == '\n';
    return lines;
  }
};

// Runs the strad binary with `arguments` (shell-quoted where needed), its output captured in
// files of `dir`. `shellPrefix` runs before it in the same shell ("ulimit -v 200000; exec ").
inline Run runStrad(const std::string& arguments, const TempDir& dir,
                    const std::string& shellPrefix = "") {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = shellPrefix + "'" + STRAD_BINARY + "' " + arguments + " >'" +
                              out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  Run run;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = readFile(out);
  run.err = readFile(err);
  return run;
}

}  // namespace strad::test
