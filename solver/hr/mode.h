// The two ways strad solves an animation (SPEC section 2, --mode): frame by frame, an
// independent hierarchy per frame (the baseline), or space-time, one hierarchy over the whole
// animation.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strad {

enum class Mode { FrameByFrame, SpaceTime };

inline constexpr std::array<Mode, 2> kModes = {Mode::FrameByFrame, Mode::SpaceTime};

// The contract's names: "static" and "spacetime".
const char* modeName(Mode mode);
// The mode of that name, none for any other text.
std::optional<Mode> modeNamed(std::string_view name);
// Every mode's name, in kModes' order.
std::vector<std::string> modeNames();

}  // namespace strad
