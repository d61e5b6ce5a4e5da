// strad: hierarchical radiosity for animated scenes. Dispatches to a subcommand and turns every
// failure into one stderr line and an exit code (SPEC section 4):
//   0 success, 1 a regression found by `compare` or an internal error (a bug in strad),
//   2 bad input (usage, scene, report), 3 a resource limit (including running out of memory).

#include <csignal>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "cli/commands.h"
#include "solver/util/atomic_file.h"
#include "solver/util/error.h"

namespace {

constexpr const char* kUsage =
    "usage: strad SUBCOMMAND [arguments]\n"
    "\n"
    "Hierarchical radiosity for animated scenes, frame by frame and space-time.\n"
    "\n"
    "subcommands:\n"
    "  solve SCENE --mode static|spacetime [--report FILE]\n"
    "      solve the whole animation in one mode and write a report\n"
    "  bench SCENE [--report FILE]\n"
    "      solve in both modes and write one report comparing them\n"
    "  lifetimes SCENE [--report FILE]\n"
    "      measure how long links stay valid across frames (the paper's section 3.1)\n"
    "  compare BASE NEW [--max-slowdown X] [--max-memory-growth X] [--max-error-growth X]\n"
    "      compare two reports; exit 1 when NEW regresses\n"
    "  reference SCENE [--stride N] [--report FILE]\n"
    "      a converged frame-by-frame solution at every Nth frame, with its self-error\n"
    "  sweep SCENE --reference FILE [--modes LIST] [--eps LIST] [--min-area LIST] [--oracle LIST]\n"
    "      runs judged against a reference: Pareto fronts and equal-error speedups\n"
    "  render SCENE --mode static|spacetime|--side-by-side --frame K[,K...] --out FILE.png\n"
    "      write frame K of the solution as seen from the scene's camera\n"
    "\n"
    "Run `strad SUBCOMMAND --help` for the flags of each.\n"
    "Exit codes: 0 success, 1 regression (compare) or internal error, 2 bad input,\n"
    "3 resource limit reached.\n";

void printError(const std::string& where, const std::string& what) {
  std::string line = "error: " + where + ": " + what;
  // One line, whatever a message carries (nlohmann and the OS can produce newlines).
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  std::fprintf(stderr, "%s\n", line.c_str());
}

int dispatch(const std::vector<std::string>& arguments) {
  if (arguments.empty()) throw strad::InputError("strad", "missing subcommand (see strad --help)");
  const std::string& command = arguments.front();
  const strad::Arguments rest(arguments.begin() + 1, arguments.end());
  if (command == "--help" || command == "-h" || command == "help") {
    strad::writeStdout(kUsage);
    return 0;
  }
  if (command == "solve") return strad::runSolveCommand(rest);
  if (command == "bench") return strad::runBenchCommand(rest);
  if (command == "lifetimes") return strad::runLifetimesCommand(rest);
  if (command == "compare") return strad::runCompareCommand(rest);
  if (command == "render") return strad::runRenderCommand(rest);
  if (command == "reference") return strad::runReferenceCommand(rest);
  if (command == "sweep") return strad::runSweepCommand(rest);
  throw strad::InputError(command,
                          "unknown subcommand (known: solve, bench, lifetimes, compare, render, "
                          "reference, sweep; "
                          "see strad --help)");
}

}  // namespace

int main(int argc, char** argv) {
  // A closed pipe (strad solve ... | head) and the file size limit (ulimit -f) must be write
  // errors (EPIPE, EFBIG), not signals that kill the process.
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    const int exitCode = dispatch(std::vector<std::string>(argv + 1, argv + argc));
    // What went to stdout (help, compare's table, a report) must have arrived.
    strad::closeStdout();
    return exitCode;
  } catch (const strad::InputError& e) {
    printError(e.where(), e.what());
    return 2;
  } catch (const strad::ResourceError& e) {
    printError("resource limit", e.what());
    return 3;
  } catch (const std::bad_alloc&) {
    printError("resource limit", "out of memory");
    return 3;
  } catch (const std::exception& e) {
    printError("internal", e.what());
    return 1;
  } catch (...) {
    printError("internal", "unknown exception");
    return 1;
  }
}
