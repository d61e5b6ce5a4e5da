// A solution file (strad-solution/1): the hierarchies a solve converged to, one per frame in
// frame-by-frame mode and one per window in space-time mode, so that a solution can be rendered
// again without solving it again. An element's geometry is derived (hr/element.h), so a
// hierarchy is stored as its tree: each element's split and radiosity line, face by face in
// pre-order. The layout is in docs/spec-extensions.md, "Solution files".
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "solver/hr/hierarchy.h"
#include "solver/hr/mode.h"
#include "solver/hr/settings.h"
#include "solver/util/atomic_file.h"

namespace strad {

inline constexpr const char* kSolutionFormat = "strad-solution/1";

// Writes the hierarchies of one solve as they converge; the file appears whole at commit().
class SolutionWriter {
 public:
  // `settings` are the solve's, resolved (SolveSetup::settings): they go in the header.
  SolutionWriter(const std::string& path, const Scene& scene, Mode mode,
                 const SolverSettings& settings);

  // The next hierarchy in frame order: its window must start where the last one's ended.
  void add(const Hierarchy& hierarchy);
  // Once every frame is written; std::logic_error when some are not.
  void commit();

 private:
  AtomicFileWriter file_;
  TimeBasis basis_;
  int frames_, framesWritten_ = 0;
};

// A solution file read for a scene: its header at once, each hierarchy when asked for.
class SolutionFile {
 public:
  // Throws InputError naming `path` when it is not a solution file of placement's scene (the
  // same scene file's bytes); `placement` must outlive this.
  SolutionFile(const std::string& path, const Placement& placement, uint64_t maxMemoryBytes);

  Mode mode() const { return mode_; }
  const std::string& path() const { return path_; }
  // The hierarchy answering `frame`, read on first use and kept until a frame of another
  // window is asked for. InputError when its bytes are not a hierarchy of the scene;
  // ResourceError when it would not fit the memory cap.
  const Hierarchy& hierarchyAt(int frame);

 private:
  struct Stored {
    FrameWindow window;
    uint64_t elements = 0;
    std::streamoff offset = 0;  // of the first element's bytes
  };
  void readIndex(std::streamoff begin, std::streamoff end);
  std::unique_ptr<Hierarchy> read(const Stored& stored);

  std::string path_;
  const Placement* placement_;
  uint64_t maxMemoryBytes_;
  std::ifstream in_;
  Mode mode_ = Mode::FrameByFrame;
  TimeBasis basis_ = TimeBasis::Constant;
  std::vector<Stored> stored_;  // in frame order, covering every frame once
  size_t loadedIndex_ = 0;
  std::unique_ptr<Hierarchy> loaded_;
};

}  // namespace strad
