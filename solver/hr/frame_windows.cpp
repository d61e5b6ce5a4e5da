#include "solver/hr/frame_windows.h"

#include <cstdint>

namespace strad {

int resolvedWindowFrames(int given, bool wasGiven, int frames) {
  const int window = wasGiven ? given : (frames > kLongAnimationFrames ? kLongAnimationWindow : 0);
  return window >= frames ? 0 : window;
}

std::vector<FrameWindow> frameWindows(int frames, int windowFrames) {
  const int count = windowFrames <= 0 ? 1 : (frames + windowFrames - 1) / windowFrames;
  std::vector<FrameWindow> windows;
  for (int w = 0; w < count; ++w)
    windows.push_back({int(int64_t(w) * frames / count), int(int64_t(w + 1) * frames / count)});
  return windows;
}

}  // namespace strad
