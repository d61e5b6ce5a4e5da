#include "solver/report/solution_file.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "solver/report/schema.h"
#include "solver/util/error.h"
#include "solver/util/json_cursor.h"
#include "solver/util/memory_cap.h"

namespace strad {

// The file's numbers are little-endian, as the machines strad builds on hold them.
static_assert(std::endian::native == std::endian::little);

namespace {

const std::string kMagic = std::string(kSolutionFormat) + "\n";
// A header is a few hundred bytes of JSON; more is no solution file's.
constexpr uint32_t kMaxHeaderBytes = 1 << 20;
// A hierarchy's bytes before its elements: its window's first and end frame, its element count.
constexpr std::streamoff kWindowBytes = 4 + 4 + 8;

// An element's bytes: its split, then its mean (and, under the linear basis, its slope) in RGB.
size_t elementBytes(TimeBasis basis) {
  return 1 + (basis == TimeBasis::Linear ? 6 : 3) * sizeof(float);
}

enum class StoredSplit : uint8_t { None = 0, Space = 1, Time = 2 };

template <typename T>
void put(std::string& bytes, T value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <typename T>
T take(const char*& at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  at += sizeof value;
  return value;
}

void putRgb(std::string& bytes, const Rgb& c) {
  for (int i = 0; i < 3; ++i) put(bytes, c[i]);
}

// Element e and its partition below it (not the overlays, which only relay), in pre-order.
void putSubtree(std::string& bytes, const Hierarchy& h, uint32_t e, uint64_t& count) {
  const Element& el = h[e];
  const StoredSplit split = el.split == Split::Space  ? StoredSplit::Space
                            : el.split == Split::Time ? StoredSplit::Time
                                                      : StoredSplit::None;
  put(bytes, uint8_t(split));
  putRgb(bytes, el.radiosity);
  if (h.hasSlopes()) putRgb(bytes, h.slope(e));
  ++count;
  for (int i = 0; i < childCount(el.split); ++i) putSubtree(bytes, h, el.firstChild + i, count);
}

}  // namespace

SolutionWriter::SolutionWriter(const std::string& path, const Scene& scene, Mode mode,
                               const SolverSettings& settings)
    : file_(path), basis_(settings.timeBasis.value()), frames_(scene.animation.frames) {
  const nlohmann::json header = {{"format", kSolutionFormat},
                                 {"mode", modeName(mode)},
                                 {"scene_hash", scene.contentHash},
                                 {"frames", frames_},
                                 {"faces", scene.faces.size()},
                                 {"time_basis", timeBasisName(basis_)},
                                 {"settings", settings}};
  const std::string text = header.dump();
  std::string bytes = kMagic;
  put(bytes, uint32_t(text.size()));
  file_.write(bytes + text);
}

void SolutionWriter::add(const Hierarchy& hierarchy) {
  const FrameWindow window = hierarchy.window();
  if (window.begin != framesWritten_)
    throw std::logic_error("a solution's hierarchies out of frame order");
  std::string elements;
  uint64_t count = 0;
  for (uint32_t root = 0; root < hierarchy.rootCount(); ++root)
    putSubtree(elements, hierarchy, root, count);
  std::string head;
  put(head, uint32_t(window.begin));
  put(head, uint32_t(window.end));
  put(head, count);
  file_.write(head);
  file_.write(elements);
  framesWritten_ = window.end;
}

void SolutionWriter::commit() {
  if (framesWritten_ != frames_) throw std::logic_error("a solution file missing frames");
  file_.commit();
}

namespace {

// The elements' bytes of one hierarchy, read into it in the order they were written.
class ElementReader {
 public:
  ElementReader(const std::string& bytes, TimeBasis basis, std::string where)
      : at_(bytes.data()),
        end_(bytes.data() + bytes.size()),
        basis_(basis),
        where_(std::move(where)) {}

  // Reads element e and, when it is split, its children's subtrees.
  void readSubtree(Hierarchy& h, uint32_t e, int spaceLevels) {
    if (at_ == end_) fail("ends inside a face's tree");
    const uint8_t split = take<uint8_t>(at_);
    RadiosityLine line{takeRgb(), basis_ == TimeBasis::Linear ? takeRgb() : Rgb(0.0f)};
    h.setLine(e, line);
    if (split == uint8_t(StoredSplit::Space)) {
      if (spaceLevels == Hierarchy::kMaxSpaceLevels)
        fail("splits an element in space more than " + std::to_string(Hierarchy::kMaxSpaceLevels) +
             " times");
      const uint32_t first = h.splitInSpace(e);
      for (uint32_t i = 0; i < 4; ++i) readSubtree(h, first + i, spaceLevels + 1);
    } else if (split == uint8_t(StoredSplit::Time)) {
      if (h[e].frameCount() < 2) fail("splits an element of one frame in time");
      const uint32_t first = h.splitInTime(e);
      for (uint32_t i = 0; i < 2; ++i) readSubtree(h, first + i, spaceLevels);
    } else if (split != uint8_t(StoredSplit::None)) {
      fail("has an element of unknown split " + std::to_string(split));
    }
  }
  bool done() const { return at_ == end_; }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_, what); }

 private:
  Rgb takeRgb() {
    Rgb c;
    for (int i = 0; i < 3; ++i) {
      c[i] = take<float>(at_);
      if (!std::isfinite(c[i])) fail("holds a radiosity that is not a finite number");
    }
    return c;
  }

  const char* at_;
  const char* end_;
  TimeBasis basis_;
  std::string where_;
};

}  // namespace

SolutionFile::SolutionFile(const std::string& path, const Placement& placement,
                           uint64_t maxMemoryBytes)
    : path_(path),
      placement_(&placement),
      maxMemoryBytes_(maxMemoryBytes),
      in_(path, std::ios::binary) {
  if (!in_) throw InputError(path, "cannot open: " + std::string(std::strerror(errno)));
  in_.seekg(0, std::ios::end);
  const std::streamoff size = in_.tellg();
  in_.seekg(0);
  std::string magic(kMagic.size(), '\0');
  uint32_t headerBytes = 0;
  if (!in_.read(magic.data(), std::streamsize(magic.size())) || magic != kMagic)
    throw InputError(path, std::string("is not a solution file (") + kSolutionFormat +
                               ", written by strad solve --save-solution)");
  if (!in_.read(reinterpret_cast<char*>(&headerBytes), sizeof headerBytes) ||
      headerBytes > kMaxHeaderBytes || std::streamoff(headerBytes) > size - in_.tellg())
    throw InputError(path, "its header is cut short or not one");
  std::string text(headerBytes, '\0');
  in_.read(text.data(), headerBytes);
  const nlohmann::json header = parseJson(text, path + " (header)");
  const JsonCursor c(header, path_);
  if (c["format"].string() != kSolutionFormat)
    c["format"].fail("is not " + std::string(kSolutionFormat));
  const Scene& scene = placement.scene();
  if (c["scene_hash"].string() != scene.contentHash)
    c["scene_hash"].fail("is not the scene's " + scene.contentHash +
                         ": a solution of another scene (or of another version of it)");
  if (c["frames"].integer() != scene.animation.frames || c["faces"].count() != scene.faces.size())
    c.fail("its frames or faces are not the scene's");
  const auto mode = modeNamed(c["mode"].string());
  if (!mode) c["mode"].fail("is not a mode");
  mode_ = *mode;
  const auto basis = timeBasisNamed(c["time_basis"].string());
  if (!basis) c["time_basis"].fail("is not a time basis");
  basis_ = *basis;
  readIndex(in_.tellg(), size);
}

void SolutionFile::readIndex(std::streamoff begin, std::streamoff end) {
  const int frames = placement_->frames();
  const uint64_t faces = placement_->scene().faces.size();
  for (std::streamoff at = begin; at < end;) {
    if (end - at < kWindowBytes) throw InputError(path_, "ends inside a hierarchy's window");
    uint32_t first = 0, last = 0;
    uint64_t elements = 0;
    in_.seekg(at);
    in_.read(reinterpret_cast<char*>(&first), 4);
    in_.read(reinterpret_cast<char*>(&last), 4);
    in_.read(reinterpret_cast<char*>(&elements), 8);
    const int expected = stored_.empty() ? 0 : stored_.back().window.end;
    if (int64_t(first) != expected || last <= first || int64_t(last) > frames)
      throw InputError(path_, "a hierarchy's frames [" + std::to_string(first) + ", " +
                                  std::to_string(last) + ") do not follow the last's, [0, " +
                                  std::to_string(expected) + ")");
    const uint64_t bytesLeft = uint64_t(end - at - kWindowBytes);
    if (elements < faces || elements > bytesLeft / elementBytes(basis_))
      throw InputError(path_, "the hierarchy of frames from " + std::to_string(first) +
                                  " has a wrong element count or is cut short");
    stored_.push_back({{int(first), int(last)}, elements, at + kWindowBytes});
    at += kWindowBytes + std::streamoff(elements * elementBytes(basis_));
  }
  if (stored_.empty() || stored_.back().window.end != frames)
    throw InputError(path_, "does not hold every frame of the scene: it was cut short");
}

const Hierarchy& SolutionFile::hierarchyAt(int frame) {
  for (size_t i = 0; i < stored_.size(); ++i) {
    const FrameWindow w = stored_[i].window;
    if (frame < w.begin || frame >= w.end) continue;
    if (!loaded_ || loadedIndex_ != i) {
      loaded_.reset();
      loaded_ = read(stored_[i]);
      loadedIndex_ = i;
    }
    return *loaded_;
  }
  throw std::out_of_range("frame " + std::to_string(frame) + " is outside the solution");
}

std::unique_ptr<Hierarchy> SolutionFile::read(const Stored& stored) {
  const FrameWindow w = stored.window;
  const std::string where = path_ + ": the hierarchy of frames " + std::to_string(w.begin) +
                            " to " + std::to_string(w.end - 1);
  const uint64_t fileBytes = stored.elements * elementBytes(basis_);
  enforceMemoryCap(maxMemoryBytes_,
                   fileBytes + stored.elements * (sizeof(Element) +
                                                  (basis_ == TimeBasis::Linear ? sizeof(Rgb) : 0)),
                   "the " + std::to_string(stored.elements) + " elements of " + where);
  std::string bytes(fileBytes, '\0');
  in_.seekg(stored.offset);
  if (!in_.read(bytes.data(), std::streamsize(fileBytes)))
    throw InputError(where, "cannot be read: the file changed or is cut short");
  auto hierarchy = std::make_unique<Hierarchy>(*placement_, w, basis_);
  ElementReader reader(bytes, basis_, where);
  for (uint32_t root = 0; root < hierarchy->rootCount(); ++root)
    reader.readSubtree(*hierarchy, root, 0);
  if (!reader.done() || hierarchy->size() != stored.elements)
    reader.fail("holds more elements than its faces' trees");
  return hierarchy;
}

}  // namespace strad
