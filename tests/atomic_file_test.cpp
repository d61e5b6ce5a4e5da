// Writing outputs (SPEC section 4): regular files replaced whole, devices and FIFOs written
// through, symlinks followed, inputs never overwritten, and no temporary file left behind by a
// signal.

#include "solver/util/atomic_file.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include "solver/util/error.h"
#include "solver/util/remove_on_signal.h"
#include "tests/support.h"

using namespace strad;
namespace fs = std::filesystem;
using test::readFile;
using test::TempDir;
using test::writeFile;

namespace {

size_t entryCount(const fs::path& directory) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(directory)) ++n;
  return n;
}

// How a forked child that ran `body` ended: "signal N" or "exit N".
template <typename Body>
std::string childEnding(Body body) {
  const pid_t child = ::fork();
  if (child == 0) {
    body();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                             : "exit " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

TEST_CASE("a FIFO is written straight through to its reader and stays a FIFO", "[output]") {
  const TempDir dir;
  const fs::path fifo = dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  const std::string bytes(1 << 20, 'x');  // more than a pipe holds: the writer waits for reads
  std::string received;
  std::thread reader([&] { received = readFile(fifo); });
  writeFileAtomically(fifo, bytes);
  reader.join();
  CHECK(received == bytes);
  CHECK(fs::is_fifo(fifo));
  CHECK(entryCount(dir.path()) == 1);
}

TEST_CASE("/dev/null is written through, never replaced", "[output]") {
  if (::access("/dev/null", W_OK) != 0) FAIL("/dev/null is not writable here: the test needs it");
  writeFileAtomically("/dev/null", "report\n");
  CHECK(fs::is_character_file("/dev/null"));
  CHECK_NOTHROW(checkWritable("/dev/null"));
}

TEST_CASE("a file written in parts appears whole at commit, or not at all", "[output]") {
  const TempDir dir;
  const fs::path file = dir.path() / "solution.bin";
  writeFile(file, "old");
  {
    AtomicFileWriter parts(file);
    parts.write("new ");
    parts.write("parts");
    CHECK(readFile(file) == "old");
    CHECK(entryCount(dir.path()) == 2);  // the file and its temporary beside it
    parts.commit();
    CHECK_THROWS_AS(parts.write("more"), std::logic_error);
  }
  CHECK(readFile(file) == "new parts");
  {
    AtomicFileWriter abandoned(file);
    abandoned.write("lost");
  }
  CHECK(readFile(file) == "new parts");
  CHECK(entryCount(dir.path()) == 1);
}

TEST_CASE("symlinks are followed to the file at the end of the chain, and stay links", "[output]") {
  const TempDir dir;
  fs::create_directory(dir / "real");
  writeFile(dir / "real" / "r.json", "old");
  fs::create_symlink("real/r.json", dir / "one");
  fs::create_symlink(dir / "one", dir / "two");  // absolute, to a link
  writeFileAtomically(dir / "two", "new");
  CHECK(fs::is_symlink(dir / "one"));
  CHECK(fs::is_symlink(dir / "two"));
  CHECK(readFile(dir / "real" / "r.json") == "new");
  CHECK(entryCount(dir / "real") == 1);

  fs::create_symlink("real/missing.json", dir / "dangling");
  writeFileAtomically(dir / "dangling", "created");
  CHECK(fs::is_symlink(dir / "dangling"));
  CHECK(readFile(dir / "real" / "missing.json") == "created");

  fs::create_symlink("loop-b", dir / "loop-a");
  fs::create_symlink("loop-a", dir / "loop-b");
  CHECK_THROWS_WITH(writeFileAtomically(dir / "loop-a", "x"), "too many levels of symbolic links");
  fs::create_symlink("nowhere/r.json", dir / "into-missing-directory");
  CHECK_THROWS_AS(checkWritable(dir / "into-missing-directory"), InputError);
}

TEST_CASE("a temporary name too long to remove on a signal is refused before writing", "[output]") {
  const TempDir dir;
  std::string longPath = dir.path().string();
  while (longPath.size() < RemoveOnSignal::kMaxPathBytes) longPath += "/.";
  longPath += "/r.json";
  CHECK_THROWS_WITH(writeFileAtomically(longPath, "x"), "file name too long");
  CHECK(entryCount(dir.path()) == 0);
}

TEST_CASE("an input of the run is no place for an output, through any link", "[output]") {
  const TempDir dir;
  writeFile(dir / "scene.json", "{}");
  fs::create_hard_link(dir / "scene.json", dir / "hard");
  fs::create_symlink("scene.json", dir / "soft");
  const std::vector<fs::path> inputs = {dir / "other.obj", dir / "scene.json"};
  for (const char* name : {"scene.json", "hard", "soft"}) {
    INFO(name);
    CHECK_THROWS_AS(checkNotAnInput(dir / name, inputs), InputError);
  }
  CHECK_NOTHROW(checkNotAnInput(dir / "report.json", inputs));
  CHECK_NOTHROW(checkNotAnInput("/dev/null", inputs));
}

TEST_CASE("SIGINT, SIGTERM and SIGHUP during a write remove the temporary file", "[output]") {
  const TempDir dir;
  const fs::path temporary = dir / "r.json.tmp.1";
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
    INFO("signal " << signal);
    writeFile(temporary, "half a report");
    CHECK(childEnding([&] {
            const RemoveOnSignal guard(temporary.string());
            std::raise(signal);
          }) == "signal " + std::to_string(signal));
    CHECK_FALSE(fs::exists(temporary));
  }
  // An ignored signal (nohup's SIGHUP) stays ignored: the write goes on.
  writeFile(temporary, "half a report");
  CHECK(childEnding([&] {
          std::signal(SIGHUP, SIG_IGN);
          const RemoveOnSignal guard(temporary.string());
          std::raise(SIGHUP);
        }) == "exit 0");
  CHECK(fs::exists(temporary));
  // After the write, the handler that was there before is back.
  CHECK(childEnding([&] {
          std::signal(SIGTERM, [](int) { ::_exit(7); });
          { const RemoveOnSignal guard(temporary.string()); }
          std::raise(SIGTERM);
        }) == "exit 7");
  CHECK(fs::exists(temporary));
}
