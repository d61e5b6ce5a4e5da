// Either mode's driver by its Mode: what the commands call.
#pragma once

#include "baseline/frame_by_frame.h"
#include "baseline/space_time.h"

namespace strad {

Solution solve(const SolveSetup& setup, Mode mode, const Progress& progress = {},
               const SolutionObserver& observer = {});

}  // namespace strad
