#include "cli/progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace strad {

ProgressBar::ProgressBar()
    : enabled_(isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fputc('\n', stderr);
}

void ProgressBar::update(const ProgressReport& report) {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  char frames[64];
  if (report.frameEnd - report.frameBegin == 1)
    std::snprintf(frames, sizeof frames, "frame %d of %d", report.frameBegin + 1, report.frames);
  else
    std::snprintf(frames, sizeof frames, "frames %d-%d of %d together", report.frameBegin + 1,
                  report.frameEnd, report.frames);
  std::fprintf(stderr,
               "\r\033[K%s  pass %llu, %llu links  iteration %llu, change %.1e (converged at "
               "%.0e)  %.1f s",
               frames, static_cast<unsigned long long>(report.pass),
               static_cast<unsigned long long>(report.links),
               static_cast<unsigned long long>(report.iteration), report.change, report.target,
               elapsed);
  std::fflush(stderr);
  drawn_ = true;
}

void warnIfNotConverged(const Solution& solution, const std::string& what) {
  if (solution.converged) return;
  if (solution.precisionLimited) {
    std::fprintf(stderr,
                 "warning: %s: the %s solve stopped where single precision no longer moves the "
                 "radiosity (its last step changed it by %.2g of the largest, more than "
                 "--tolerance %g allows at this reflectance); the report says \"converged\": "
                 "false, \"precision_limited\": true\n",
                 what.c_str(), modeName(solution.mode), solution.lastChange,
                 solution.settings.tolerance);
    return;
  }
  std::fprintf(stderr,
               "warning: %s: the %s solve stopped at --max-iterations %d before converging "
               "(its last step changed the radiosity by %.2g of the largest); the report says "
               "\"converged\": false\n",
               what.c_str(), modeName(solution.mode), solution.settings.maxIterations,
               solution.lastChange);
}

}  // namespace strad
