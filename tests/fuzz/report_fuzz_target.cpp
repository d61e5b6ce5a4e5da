// The report fuzzer's entry point (libFuzzer's LLVMFuzzerTestOneInput): any input must read as a
// strad-report/1, strad-sweep/1 or strad-reference/1 document and compare with itself, or be
// refused as bad input (SPEC section 4). Anything else, an other exception, a sanitizer report
// or an abort, is a crash. scripts/fuzz.sh runs it under ASan and UBSan; strad_fuzz_replay_reports
// runs its seeds in every build.
//
// An input is the document's JSON. A reference is read against the analytic scene
// blocker-passing, whose scene hash the seeds carry.

#include <cstdint>
#include <string>
#include <vector>

#include "solver/report/comparison.h"
#include "solver/report/reference_report.h"
#include "solver/report/sweep_report.h"
#include "solver/scene/scene_loader.h"
#include "solver/util/error.h"
#include "tests/support.h"

namespace {

using namespace strad;

const Scene& referenceScene() {
  static const Scene scene = test::analyticScene("blocker-passing");
  return scene;
}

// Reads the document as its format says, then compares it with itself, as `strad compare` and
// `strad sweep --reference` would.
void readAndCompare(const std::string& path) {
  const JsonDocument document(
      path, std::vector<std::string>{kReportFormat, kSweepFormat, kReferenceFormat});
  if (document.format() == kReferenceFormat) {
    const Reference reference = readReference(document, referenceScene());
    referenceSummaryToJson(reference, path);
    return;
  }
  const JsonDocument again(path, std::vector<std::string>{kReportFormat, kSweepFormat});
  formatComparison(compareReports(document, again, ComparisonLimits{}));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const test::TempDir dir;
  const std::string path = (dir / "fuzz.json").string();
  test::writeFile(path, std::string(reinterpret_cast<const char*>(data), size));
  try {
    readAndCompare(path);
  } catch (const InputError&) {
  } catch (const ResourceError&) {
  }
  return 0;
}
