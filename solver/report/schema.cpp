#include "solver/report/schema.h"

#include <algorithm>
#include <type_traits>

#include "solver/analysis/work_model.h"
#include "solver/hr/oracle.h"
#include "solver/util/format.h"

namespace strad {

namespace {

template <typename V>
nlohmann::json valueToJson(const V& value) {
  return value;
}
// A solution's settings are those it ran with, eps set (resolveSettings).
nlohmann::json valueToJson(const std::optional<double>& value) {
  return value.value();
}
nlohmann::json valueToJson(const std::optional<TimeBasis>& basis) {
  return timeBasisName(basis.value());
}
nlohmann::json valueToJson(Clustering clustering) {
  return clusteringName(clustering);
}

struct Writer {
  nlohmann::json& j;
  template <typename V>
  void operator()(const char* key, const V& value) const {
    j[key] = valueToJson(value);
  }
};

void read(const JsonCursor& c, double& x) {
  x = c.number();
}
void read(const JsonCursor& c, std::optional<double>& x) {
  x = c.number();
}
void read(const JsonCursor& c, int& x) {
  x = c.integer();
}
void read(const JsonCursor& c, uint64_t& x) {
  x = c.count();
}
void read(const JsonCursor& c, std::string& x) {
  x = c.string();
}
// A setting given by name: `what` it is names it in the message for an unknown one.
template <typename E>
void readNamed(const JsonCursor& c, E& x, std::optional<E> (*named)(std::string_view),
               std::vector<std::string> (*names)(), const char* what) {
  const std::optional<E> value = named(c.string());
  if (!value)
    c.fail("is \"" + c.string() + "\", not " + what + " (known: " + commaList(names()) + ")");
  x = *value;
}
void read(const JsonCursor& c, std::optional<TimeBasis>& x) {
  TimeBasis basis;
  readNamed(c, basis, timeBasisNamed, timeBasisNames, "a time basis");
  x = basis;
}
void read(const JsonCursor& c, Clustering& x) {
  readNamed(c, x, clusteringNamed, clusteringNames, "a clustering");
}

struct Reader {
  const JsonCursor& c;
  // The settings named by an enum, the window and the memo's budget came after the first
  // reports, which had their defaults then: the constant time basis (read below), no clusters,
  // the whole animation in one window, a memo that never reached the default budget.
  template <typename V>
  void operator()(const char* key, V& value) const {
    const std::string_view k(key);
    if (std::is_enum_v<V> || k == "window_frames" || k == "memo_budget") {
      if (const auto found = c.find(key)) read(*found, value);
    } else {
      read(c[key], value);
    }
  }
  void operator()(const char* key, std::optional<TimeBasis>& value) const {
    value = TimeBasis::Constant;
    if (const auto found = c.find(key)) read(*found, value);
  }
};

struct Collector {
  std::vector<NamedValue>& out;
  template <typename V>
  void operator()(const char* key, const V& value) const {
    out.push_back({key, double(value)});
  }
};

}  // namespace

void to_json(nlohmann::json& j, const SolverSettings& settings) {
  j = nlohmann::json::object();
  forEachField(Writer{j}, settings);
}

void to_json(nlohmann::json& j, const PhaseTimes& timing) {
  j = nlohmann::json::object();
  forEachField(Writer{j}, timing);
}

void to_json(nlohmann::json& j, const Counts& counts) {
  j = nlohmann::json::object();
  forEachField(Writer{j}, counts);
}

void to_json(nlohmann::json& j, const ObjectRadiosity& object) {
  nlohmann::json radiosity = nlohmann::json::array();
  for (const Rgb& b : object.perFrame) radiosity.push_back({b.x, b.y, b.z});
  j = {{"name", object.name}, {"area", object.area}, {"radiosity", std::move(radiosity)}};
}

void to_json(nlohmann::json& j, const RadiosityDifference& d) {
  j = {{"mean_rel_rms", d.mean},
       {"max_rel_rms", d.max},
       {"p95_rel_rms", d.p95},
       {"per_frame", d.perFrame}};
}

nlohmann::json memoryToJson(const Solution& solution) {
  nlohmann::json byKind = nlohmann::json::object();
  forEachField([&byKind](const char* key, uint64_t bytes) { byKind[key] = bytes; },
               solution.hierarchyByKind);
  return {{"peak_rss_bytes", solution.peakRssBytes},
          {"peak_rss_source", solution.peakRssSource},
          {"hierarchy_bytes", solution.hierarchyBytes},
          {"hierarchy_bytes_by_kind", byKind},
          {"sample_memo_bytes", solution.sampleMemoBytes},
          {"visibility_bytes", solution.visibilityBytes}};
}

nlohmann::json timingToJson(const Solution& solution) {
  nlohmann::json j = solution.timing;
  if (!solution.repeatTotals_s.empty()) j["repeat_total_s"] = solution.repeatTotals_s;
  return j;
}

nlohmann::json workToJson(const Counts& counts, Mode mode) {
  const ModelledWork work = modelledWork(counts, mode);
  return {{"modelled_s", work.total_s()},
          {"rays_s", work.rays_s},
          {"form_factors_s", work.formFactors_s},
          {"gather_s", work.gather_s}};
}

SolverSettings readSettings(const JsonCursor& c) {
  SolverSettings settings;
  forEachField(Reader{c}, settings);
  // Values no run can have (the command line refuses them).
  const auto require = [&c](const char* key, bool inRange, const std::string& range) {
    if (!inRange) c[key].fail("must be " + range + ", found " + c[key].value().dump());
  };
  require("eps", *settings.eps >= 0, ">= 0");
  require("min_area", settings.minArea > 0, "> 0");
  require("threads", settings.threads >= 0, ">= 0");
  require("tolerance", settings.tolerance > 0, "> 0");
  require("max_iterations", settings.maxIterations >= 1, ">= 1");
  require("rays_per_link", settings.raysPerLink >= 1 && settings.raysPerLink <= kMaxRaysPerLink,
          "in [1, " + std::to_string(kMaxRaysPerLink) + "]");
  require("quadrature_order",
          settings.quadratureOrder >= 1 && settings.quadratureOrder <= kMaxQuadratureOrder,
          "in [1, " + std::to_string(kMaxQuadratureOrder) + "]");
  require("time_samples", settings.timeSamples >= 1, ">= 1");
  if (c.find("window_frames")) require("window_frames", settings.windowFrames >= 0, ">= 0");
  const std::vector<std::string> oracles = knownOracleNames();
  if (std::find(oracles.begin(), oracles.end(), settings.oracle) == oracles.end())
    c["oracle"].fail("is \"" + settings.oracle + "\", not an oracle (known: " + commaList(oracles) +
                     ")");
  // Which were given is a solution's (its default_settings), not known from the values.
  settings.given.reset();
  return settings;
}

std::set<std::string> givenSettingKeys(const JsonCursor& defaults) {
  std::set<std::string> given;
  const SolverSettings keys;
  forEachField([&given](const char* key, const auto&) { given.insert(key); }, keys);
  for (const JsonCursor& d : defaults.elements()) {
    const std::string key = d.string();
    if (!given.erase(key)) d.fail("is not a setting's key");
  }
  // The smallest area is given in one form or the other, never one without the other.
  if (given.count("min_area") != given.count("min_area_fraction"))
    defaults.fail("lists one of min_area and min_area_fraction without the other");
  return given;
}

Mode readMode(const JsonCursor& c) {
  const std::string name = c.string();
  if (const auto mode = modeNamed(name)) return *mode;
  c.fail("is \"" + name + "\"; expected static or spacetime");
}

PhaseTimes readTiming(const JsonCursor& c) {
  PhaseTimes timing;
  // Times, unlike some settings, are never negative. direct_s came after the first reports:
  // one without it did not measure it (0).
  forEachField(
      [&c](const char* key, double& value) {
        if (std::string_view(key) != "direct_s" || c.find(key)) value = c[key].nonNegativeNumber();
      },
      timing);
  return timing;
}

Counts readCounts(const JsonCursor& c) {
  Counts counts;
  // overlay_splits, reused_samples and the clusters' counts came after the first reports: one
  // without them made none. gathered_links came later still: one without it counted none.
  forEachField(
      [&c](const char* key, uint64_t& value) {
        const std::string_view k(key);
        const bool later = k == "overlay_splits" || k == "reused_samples" || k == "clusters" ||
                           k == "cluster_links" || k == "gathered_links";
        if (!later || c.find(key)) read(c[key], value);
      },
      counts);
  return counts;
}

std::vector<ObjectRadiosity> readObjects(const JsonCursor& c, int frames) {
  std::vector<ObjectRadiosity> objects;
  for (const JsonCursor& o : c.elements()) {
    ObjectRadiosity object{o["name"].string(), o["area"].number(), {}};
    if (!(object.area > 0)) o["area"].fail("must be > 0, found " + o["area"].value().dump());
    for (const JsonCursor& rgb : o["radiosity"].elements(size_t(frames), "frames (one each)")) {
      const Vec3 b = rgb.rgb();
      if (b.x < 0 || b.y < 0 || b.z < 0) rgb.fail("radiosity must not be negative");
      object.perFrame.emplace_back(b);
    }
    objects.push_back(std::move(object));
  }
  return objects;
}

RadiosityDifference readDifference(const JsonCursor& c, size_t frames) {
  std::vector<double> perFrame;
  for (const JsonCursor& e : c["per_frame"].elements(frames, "frames (one a reference frame)")) {
    perFrame.push_back(e.number());
    if (perFrame.back() < 0) e.fail("must not be negative");
  }
  return RadiosityDifference::of(std::move(perFrame));
}

void readMemory(const JsonCursor& c, Solution& solution) {
  solution.peakRssBytes = c["peak_rss_bytes"].count();
  solution.peakRssSource = c["peak_rss_source"].string();
  solution.hierarchyBytes = c["hierarchy_bytes"].count();
  // Reports before the memo have none.
  if (const auto memo = c.find("sample_memo_bytes")) solution.sampleMemoBytes = memo->count();
  if (const auto visibility = c.find("visibility_bytes"))
    solution.visibilityBytes = visibility->count();
  // Nor of the kinds, before they were recorded; when given, they add up to hierarchy_bytes.
  if (const auto kinds = c.find("hierarchy_bytes_by_kind")) {
    forEachField([&](const char* key, uint64_t& bytes) { bytes = (*kinds)[key].count(); },
                 solution.hierarchyByKind);
    if (solution.hierarchyByKind.total() != solution.hierarchyBytes)
      kinds->fail("adds up to " + std::to_string(solution.hierarchyByKind.total()) +
                  ", not hierarchy_bytes (" + std::to_string(solution.hierarchyBytes) + ")");
  }
}

void readTiming(const JsonCursor& c, Solution& solution) {
  solution.timing = readTiming(c);
  // Only a repeated solve has it.
  if (const auto repeats = c.find("repeat_total_s"))
    for (const JsonCursor& total : repeats->elements())
      solution.repeatTotals_s.push_back(total.nonNegativeNumber());
}

std::vector<NamedValue> namedValues(const PhaseTimes& timing) {
  std::vector<NamedValue> out;
  forEachField(Collector{out}, timing);
  return out;
}

std::vector<NamedValue> namedValues(const Counts& counts) {
  std::vector<NamedValue> out;
  forEachField(Collector{out}, counts);
  return out;
}

std::vector<std::pair<std::string, nlohmann::json>> namedSettings(const SolverSettings& settings) {
  std::vector<std::pair<std::string, nlohmann::json>> out;
  forEachField(
      [&out](const char* key, const auto& value) { out.emplace_back(key, valueToJson(value)); },
      settings);
  return out;
}

}  // namespace strad
