// A small solution with numbers chosen by hand, and the scene and run it claims, for tests of
// the reports and of `strad compare`.
#pragma once

#include "solver/report/report.h"

namespace strad::test {

inline Solution sampleSolution() {
  Solution s;
  s.mode = Mode::FrameByFrame;
  s.frames = 2;
  s.settings.eps = 0.05;
  s.settings.timeBasis = TimeBasis::Constant;
  s.settings.minArea = 0.004;  // as a solve records it, resolved for its scene
  s.settings.threads = 1;
  s.timing.total_s = 1.5;
  s.timing.gather_s = 0.25;
  s.timing.refineOverhead_s = 0.125;
  s.counts.elements = 42;
  s.counts.links = 420;
  s.counts.timeSplits = 3;
  s.hierarchyBytes = 4096;
  s.hierarchyByKind.elements = 3072;
  s.hierarchyByKind.links = 1024;
  s.peakRssBytes = 1 << 24;
  s.peakRssSource = "VmHWM";
  s.objects = {{"floor", 2.0, {Rgb(0.1f, 0.2f, 0.3f), Rgb(0.4f, 0.5f, 0.6f)}},
               {"lamp", 0.5, {Rgb(1.0f), Rgb(1.0f)}}};
  return s;
}

inline Scene sampleScene() {
  Scene scene;
  scene.name = "sample";
  scene.contentHash = "0123abcd";
  scene.animation = {1.0, 2};
  return scene;
}

inline ReportContext sampleContext() {
  RunInfo run;
  run.gitCommit = "unknown";
  run.hostname = "host";
  run.dateUtc = "2024-01-01T00:00:00Z";
  return {"scenes/sample.json", run};
}

}  // namespace strad::test
