// Space-time in windows (hr/frame_windows.h): how an animation is cut, when a solve cuts it by
// itself, and that one-frame windows are frame by frame to the bit. The seams against the truth
// are rows of the analytic table (analytic_test.cpp).
#include "solver/hr/frame_windows.h"

#include <catch2/catch.hpp>

#include "baseline/frame_by_frame.h"
#include "baseline/space_time.h"
#include "tests/support.h"

using namespace strad;

TEST_CASE("frame windows: consecutive, covering, at most the length asked, as equal as can be",
          "[windows]") {
  for (int frames : {1, 2, 7, 40, 75, 299, 3000})
    for (int length : {0, 1, 2, 7, 13, 74, 75, 150, 5000}) {
      INFO(frames << " frames, windows of " << length);
      const std::vector<FrameWindow> windows = frameWindows(frames, length);
      REQUIRE(!windows.empty());
      CHECK(windows.front().begin == 0);
      CHECK(windows.back().end == frames);
      int shortest = frames, longest = 0;
      for (size_t w = 0; w < windows.size(); ++w) {
        if (w > 0) CHECK(windows[w].begin == windows[w - 1].end);
        shortest = std::min(shortest, windows[w].count());
        longest = std::max(longest, windows[w].count());
      }
      CHECK(shortest >= 1);
      CHECK(longest - shortest <= 1);
      if (length > 0) {
        CHECK(longest <= length);
        // No more windows than the length needs.
        CHECK(int(windows.size()) == (frames + length - 1) / length);
      } else {
        CHECK(windows.size() == 1);
      }
    }
}

TEST_CASE("frame windows: a long animation is cut by itself, a given length is kept", "[windows]") {
  CHECK(resolvedWindowFrames(0, false, kLongAnimationFrames) == 0);
  CHECK(resolvedWindowFrames(0, false, kLongAnimationFrames + 1) == kLongAnimationWindow);
  CHECK(resolvedWindowFrames(0, true, 3000) == 0);
  CHECK(resolvedWindowFrames(40, true, 75) == 40);
  // A window that holds the whole animation is the whole animation.
  CHECK(resolvedWindowFrames(75, true, 75) == 0);
  CHECK(resolvedWindowFrames(500, true, 75) == 0);
  // Resolved per mode on a scene: only space-time where something moves is cut.
  const Scene moving = test::analyticScene("blocker-crossing");
  const Scene still = test::analyticScene("static-room");
  SolverSettings settings;
  settings.windowFrames = 7;
  settings.given->insert("window_frames");
  CHECK(SolveSetup(moving, settings).settings(Mode::SpaceTime).windowFrames == 7);
  CHECK(SolveSetup(still, settings).settings(Mode::SpaceTime).windowFrames == 0);
}

TEST_CASE("frame windows: one-frame windows are frame by frame, to the bit", "[windows]") {
  const Scene scene = test::analyticScene("blocker-crossing");
  // The same eps for both modes: space-time's default differs.
  SolverSettings settings;
  settings.eps = 0.002;
  settings.windowFrames = 1;
  settings.given->insert("window_frames");
  const SolveSetup setup(scene, settings);
  const Solution frames = solveFrameByFrame(setup), windows = solveSpaceTime(setup);
  REQUIRE(windows.frames == scene.animation.frames);
  REQUIRE(windows.objects.size() == frames.objects.size());
  for (size_t o = 0; o < frames.objects.size(); ++o)
    for (int k = 0; k < frames.frames; ++k) {
      INFO(frames.objects[o].name << " at frame " << k);
      CHECK(windows.objects[o].perFrame[k] == frames.objects[o].perFrame[k]);
    }
  CHECK(windows.counts.links == frames.counts.links);
  CHECK(windows.counts.elements == frames.counts.elements);
  CHECK(windows.counts.timeSplits == 0);
}
