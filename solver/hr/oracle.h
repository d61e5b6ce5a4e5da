// Refinement oracles, the extension point where refinement strategies are compared
// (docs/oracles.md, --oracle NAME). An oracle estimates a link's form factor with its errors
// over space and over time, and decides from the error a link makes in its receiver whether
// the link must be refined; the solver then splits the end the error points to.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solver/accel/visibility.h"
#include "solver/hr/hierarchy.h"
#include "solver/hr/settings.h"

namespace strad {

class FrameSampleMemo;  // hr/frame_sample_memo.h

struct LinkEstimate {
  double formFactor = 0;  // F_{receiver <- sender}, as stored in Link
  // Under the linear time basis, the slope per frame of the classic form factor over the
  // frames both cover (docs/formulation.md 8.2); 0 under the constant basis.
  double formFactorSlope = 0;
  // Estimated errors of formFactor: its variation over the elements' surfaces (at fixed
  // times) and over the frames both cover (at fixed points). Which is larger says whether a
  // refinement splits in space or in time.
  double spaceError = 0;
  double timeError = 0;
};

// Work done by estimates, accumulated per thread and summed; and where an estimate may find
// the frames the round before sampled (none outside a solve, or in a one-frame window).
struct OracleWork {
  uint64_t rays = 0, formFactors = 0;
  uint64_t clearShafts = 0;                           // visibility estimates that needed no ray
  uint64_t reusedSamples = 0;                         // frame estimates found in the memo
  uint64_t visibilityTicks = 0, formFactorTicks = 0;  // CPU time, in ticks() (util/timer.h)
  FrameSampleMemo* memo = nullptr;                    // not summed
  OracleWork& operator+=(const OracleWork& o);
};

// What a refinement decision may know of a link beyond its own error: the error every link
// reaching its receiver (or the receiver's ancestors) makes at the most crowded of the
// receiver's leaves, and how many links that is. Filled only for oracles that ask
// (Oracle::needsReceiverBudget).
struct ReceiverBudget {
  double radiosity = 0;   // the receiver's, largest channel
  double totalError = 0;  // sum of the links' errors in radiosity
  uint32_t links = 0;
};

// What a refinement does with a link that asks for a space split of an element split in time
// already: push the link down to the time children (the paper's way), or move it to the
// element's overlays, which split it in space over its whole life (hr/overlays.h).
enum class CompetingSplits { Pushdown, Overlay };

class Oracle {
 public:
  virtual ~Oracle() = default;
  virtual std::string name() const = 0;
  // Estimates the link receiver <- sender over the frames both cover. Thread-safe.
  virtual LinkEstimate estimate(const Hierarchy& hierarchy, uint32_t receiver, uint32_t sender,
                                OracleWork& work) const = 0;
  // Whether a link whose error in its receiver's radiosity is `error` (its estimate times the
  // receiver's reflectance and the sender's radiosity) must be refined. `tolerance` is
  // eps * brightest * (1 - the largest reflectance): an error d in a gathered radiosity comes
  // back about d / (1 - rho) after the bounces. Hanrahan's BF criterion: error > tolerance.
  virtual bool mustRefine(double error, double tolerance, double brightest,
                          const ReceiverBudget& receiver) const;
  virtual bool needsReceiverBudget() const { return false; }
  virtual CompetingSplits competingSplits() const { return CompetingSplits::Pushdown; }
  // Whether the link's form factor may differ between the frames both elements cover. Under
  // CompetingSplits::Overlay only a link that may not goes to overlays: over the whole life
  // its form factor is then each time child's, and nothing is lost by not pushing it down.
  virtual bool mayVaryInTime(const Hierarchy& hierarchy, uint32_t receiver, uint32_t sender) const {
    return true;
  }
  // The bytes of the oracle's own structures over its frames (occluders, motion volumes).
  virtual uint64_t bytes() const { return 0; }
};

// An oracle of the registry: its --oracle name, a line for --help, and how to make it.
struct OracleEntry {
  std::string name, description;
  std::function<std::unique_ptr<Oracle>(const Visibility&, const SolverSettings&)> make;
};
const std::vector<OracleEntry>& oracleRegistry();

// The names makeOracle knows, in the registry's order.
std::vector<std::string> knownOracleNames();

// Throws InputError("--oracle", ...) for a name makeOracle does not know.
void checkOracleName(const std::string& name);

// The oracle named by --oracle; throws InputError("--oracle", ...) for an unknown name.
std::unique_ptr<Oracle> makeOracle(const std::string& name, const Visibility& visibility,
                                   const SolverSettings& settings);

}  // namespace strad
