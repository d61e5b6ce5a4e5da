#include "solver/hr/mode.h"

namespace strad {

const char* modeName(Mode mode) {
  return mode == Mode::SpaceTime ? "spacetime" : "static";
}

std::optional<Mode> modeNamed(std::string_view name) {
  for (Mode mode : kModes)
    if (name == modeName(mode)) return mode;
  return std::nullopt;
}

std::vector<std::string> modeNames() {
  std::vector<std::string> names;
  for (Mode mode : kModes) names.push_back(modeName(mode));
  return names;
}

}  // namespace strad
