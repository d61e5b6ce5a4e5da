// A window of an animation's frames: consecutive whole frames, numbered as in the animation.
#pragma once

namespace strad {

struct FrameWindow {
  int begin = 0, end = 1;  // [begin, end)
  int count() const { return end - begin; }
};

}  // namespace strad
