#include "solver/hr/oracle.h"

#include "solver/hr/bf_oracle.h"
#include "solver/hr/bounded_oracle.h"
#include "solver/hr/receiver_oracle.h"
#include "solver/util/error.h"
#include "solver/util/format.h"

namespace strad {

OracleWork& OracleWork::operator+=(const OracleWork& o) {
  rays += o.rays;
  formFactors += o.formFactors;
  clearShafts += o.clearShafts;
  reusedSamples += o.reusedSamples;
  visibilityTicks += o.visibilityTicks;
  formFactorTicks += o.formFactorTicks;
  return *this;
}

bool Oracle::mustRefine(double error, double tolerance, double, const ReceiverBudget&) const {
  return error > tolerance;
}

const std::vector<OracleEntry>& oracleRegistry() {
  // A new oracle: its class in a file of its own, and a line here (docs/oracles.md).
  static const std::vector<OracleEntry> entries = {
      {"bf",
       "Hanrahan's BF over space and time; frames sampled where motion volumes may enter a "
       "link's shaft (the default)",
       [](const Visibility& v, const SolverSettings& s) {
         return std::make_unique<BfOracle>(v, s);
       }},
      {"bf-uniform", "BF with frames sampled evenly over a link's life (Damez and Sillion 1999)",
       [](const Visibility& v, const SolverSettings& s) {
         return std::make_unique<BfOracle>(v, s, BfOptions{"bf-uniform", TimeSampling::Uniform});
       }},
      {"bf-overlay",
       "BF whose links that do not vary in time split time-split elements in space by overlays, "
       "not pushdowns (the paper's future work 2)",
       [](const Visibility& v, const SolverSettings& s) {
         return std::make_unique<BfOracle>(
             v, s,
             BfOptions{"bf-overlay", TimeSampling::MotionVolumes, false, CompetingSplits::Overlay});
       }},
      {"bf-receiver",
       "BF against the receiver's own radiosity, with a floor at 1 % of the brightest",
       [](const Visibility& v, const SolverSettings& s) {
         return std::make_unique<ReceiverOracle>(v, s);
       }},
      {"volumes",
       "BF with motion volumes bounding visibility over a link's life: no transient shadow "
       "missed, no time split where no volume enters (the paper's future work 1)",
       [](const Visibility& v, const SolverSettings& s) {
         return std::make_unique<BfOracle>(v, s,
                                           BfOptions{"volumes", TimeSampling::MotionVolumes, true});
       }},
      {"bounded",
       "BF errors as bounds shared among the links reaching a receiver (Lischinski, Tampieri "
       "and Greenberg 1994)",
       [](const Visibility& v, const SolverSettings& s) {
         return std::make_unique<BoundedOracle>(v, s);
       }},
  };
  return entries;
}

std::vector<std::string> knownOracleNames() {
  std::vector<std::string> names;
  for (const OracleEntry& entry : oracleRegistry()) names.push_back(entry.name);
  return names;
}

namespace {

const OracleEntry& entryNamed(const std::string& name) {
  for (const OracleEntry& entry : oracleRegistry())
    if (entry.name == name) return entry;
  throw InputError("--oracle",
                   "unknown oracle '" + name + "' (known: " + commaList(knownOracleNames()) + ")");
}

}  // namespace

void checkOracleName(const std::string& name) {
  entryNamed(name);
}

std::unique_ptr<Oracle> makeOracle(const std::string& name, const Visibility& visibility,
                                   const SolverSettings& settings) {
  return entryNamed(name).make(visibility, settings);
}

}  // namespace strad
