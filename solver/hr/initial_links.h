// The pairs of elements the initial links join, before any refinement: the top elements of two
// faces that may exchange light.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "solver/hr/solve_state.h"

namespace strad {

// The (receiver, sender) pairs in the order of the initial links: by receiving face, then by
// sending face, then by each face's top elements (the leaves of its tree) depth first.
std::vector<std::pair<uint32_t, uint32_t>> initialLinkPairs(const SolveState& state);

}  // namespace strad
