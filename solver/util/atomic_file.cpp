#include "solver/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "solver/util/error.h"
#include "solver/util/fd_io.h"
#include "solver/util/remove_on_signal.h"

namespace strad {

namespace {

std::string errnoText() {
  return std::strerror(errno);
}

// A write that failed for want of room: a full disk or quota, or the file size limit (ulimit
// -f; main ignores SIGXFSZ so that the write fails with EFBIG rather than kill the process).
bool outOfRoom(int error) {
  return error == ENOSPC || error == EDQUOT || error == EFBIG;
}

// Throws for a failed write to `shownName` with errno `error`: ResourceError (exit 3) when the
// output had no room, else InputError.
[[noreturn]] void throwWriteFailure(const std::string& shownName, int error) {
  const std::string reason = std::strerror(error);
  if (outOfRoom(error))
    throw ResourceError(shownName + ": cannot write: " + reason +
                        (error == EFBIG ? " (the file size limit, ulimit -f)" : ""));
  throw InputError(shownName, "cannot write: " + reason);
}

std::filesystem::path directoryOf(const std::filesystem::path& file) {
  return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

// A crash between rename and the directory reaching the disk could lose the new name; syncing
// the directory closes that window. Failing to do so does not make the file wrong.
void syncDirectory(const std::filesystem::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// The names a temporary file beside `destination` tries, in turn: the destination's name (its
// first bytes, so that the temporary name stays within the directory's limit on names
// whatever the destination's), ".tmp.", the process id, and from the second on ".N". A name
// taken (a stale file of an earlier process that had the same id) is passed over.
constexpr int kTemporaryNames = 100;
// Room for ".tmp.", a process id of up to 10 digits and ".99".
constexpr size_t kTemporarySuffixBytes = 18;

std::filesystem::path temporaryName(const std::filesystem::path& destination, int attempt) {
  const std::filesystem::path directory = directoryOf(destination);
  const long nameMax = ::pathconf(directory.c_str(), _PC_NAME_MAX);
  const size_t limit = nameMax > long(kTemporarySuffixBytes) ? size_t(nameMax) : 255;
  std::string stem = destination.filename().string();
  if (stem.size() > limit - kTemporarySuffixBytes) {
    stem.resize(limit - kTemporarySuffixBytes);
    // Not inside a UTF-8 sequence: a last character beyond ASCII goes, cut or whole.
    while (!stem.empty() && (static_cast<unsigned char>(stem.back()) & 0xC0) == 0x80)
      stem.pop_back();
    if (!stem.empty() && static_cast<unsigned char>(stem.back()) >= 0xC0) stem.pop_back();
  }
  std::string name = stem + ".tmp." + std::to_string(::getpid());
  if (attempt > 0) name += "." + std::to_string(attempt);
  return directory / name;
}

// A new temporary file beside a destination, removed on SIGINT, SIGTERM and SIGHUP while it
// lives and by its destructor unless it was renamed.
class TemporaryFile {
 public:
  // Throws InputError(shownName, ...) when no temporary file can be made there.
  TemporaryFile(const std::filesystem::path& destination, const std::string& shownName) {
    for (int attempt = 0; attempt < kTemporaryNames; ++attempt) {
      path_ = temporaryName(destination, attempt);
      // Installed first: a signal between creating the file and guarding it would leave it.
      try {
        removeOnSignal_.emplace(path_.string());
      } catch (const std::length_error&) {
        throw InputError(shownName, "file name too long");
      }
      fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      if (fd_ >= 0) return;
      const int error = errno;
      removeOnSignal_.reset();
      if (outOfRoom(error)) throwWriteFailure(shownName, error);
      if (error != EEXIST)
        throw InputError(shownName, "cannot create file: " + std::string(std::strerror(error)));
    }
    throw InputError(shownName, "cannot create file: the temporary names up to " +
                                    path_.filename().string() + " are all taken");
  }
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!renamed_) ::unlink(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  int fd() const { return fd_; }
  // Syncs and closes the file, then renames it to `destination`; returns 0, or the errno of the
  // step that failed.
  int commit(const std::filesystem::path& destination) {
    int error = ::fsync(fd_) != 0 ? errno : 0;
    if (::close(fd_) != 0 && error == 0) error = errno;
    fd_ = -1;
    if (error == 0 && ::rename(path_.c_str(), destination.c_str()) != 0) error = errno;
    renamed_ = error == 0;
    return error;
  }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool renamed_ = false;
  std::optional<RemoveOnSignal> removeOnSignal_;
};

// Where a write to `path` lands: the file at the end of its chain of symlinks (the path
// itself when it is not a symlink), so that the links stay links.
std::filesystem::path followSymlinks(const std::filesystem::path& path) {
  // As the kernel's own limit on a chain of links (ELOOP).
  constexpr int kMaxLinks = 40;
  std::filesystem::path destination = path;
  std::error_code error;
  for (int links = 0;
       std::filesystem::is_symlink(std::filesystem::symlink_status(destination, error)); ++links) {
    if (links == kMaxLinks) throw InputError(path.string(), "too many levels of symbolic links");
    const std::filesystem::path target = std::filesystem::read_symlink(destination, error);
    destination = target.is_absolute() ? target : directoryOf(destination) / target;
  }
  return destination;
}

}  // namespace

// The temporary file beside the destination, or for a device or a FIFO the destination itself.
struct AtomicFileWriter::Output {
  std::filesystem::path destination;  // the file at the end of the path's symlinks
  std::optional<TemporaryFile> temporary;
  int throughFd = -1;
  int fd() const { return temporary ? temporary->fd() : throughFd; }
};

AtomicFileWriter::AtomicFileWriter(const std::filesystem::path& path)
    : shownName_(path.string()), output_(std::make_unique<Output>()) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    if (std::filesystem::is_directory(status)) throw InputError(shownName_, "is a directory");
    output_->throughFd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (output_->throughFd < 0)
      throw InputError(shownName_, "cannot open for writing: " + errnoText());
    return;
  }
  // A symlink's target is replaced, in the target's directory, so the link stays a link.
  output_->destination = followSymlinks(path);
  output_->temporary.emplace(output_->destination, shownName_);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (output_ && output_->throughFd >= 0) ::close(output_->throughFd);
}

void AtomicFileWriter::write(std::string_view bytes) {
  if (!output_) throw std::logic_error("writing to a committed file");
  if (const int error = writeAll(output_->fd(), bytes)) throwWriteFailure(shownName_, error);
}

void AtomicFileWriter::commit() {
  if (!output_) throw std::logic_error("committing a file twice");
  const std::unique_ptr<Output> output = std::move(output_);
  if (!output->temporary) {
    const int fd = std::exchange(output->throughFd, -1);
    if (::close(fd) != 0) throwWriteFailure(shownName_, errno);
    return;
  }
  if (const int error = output->temporary->commit(output->destination))
    throwWriteFailure(shownName_, error);
  syncDirectory(directoryOf(output->destination));
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  AtomicFileWriter file(path);
  file.write(bytes);
  file.commit();
}

void writeStdout(std::string_view bytes) {
  errno = 0;
  std::cout.flush();
  if (!std::cout) throwWriteFailure("stdout", errno != 0 ? errno : EIO);
  if (const int error = writeAll(STDOUT_FILENO, bytes)) throwWriteFailure("stdout", error);
}

void closeStdout() {
  writeStdout("");
  // Linux closes the descriptor even when close is interrupted, and what it would have said
  // is lost: not a failure to report. EBADF: stdout was never open, and nothing was written.
  if (::close(STDOUT_FILENO) != 0 && errno != EINTR && errno != EBADF)
    throwWriteFailure("stdout", errno);
}

void checkWritable(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) throw InputError(path.string(), "is a directory");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    if (::access(path.c_str(), W_OK) != 0)
      throw InputError(path.string(), "is not writable: " + errnoText());
    return;
  }
  const std::filesystem::path destination = followSymlinks(path);
  const std::filesystem::path directory = directoryOf(destination);
  if (!std::filesystem::is_directory(directory, error))
    throw InputError(path.string(), std::filesystem::exists(directory, error)
                                        ? directory.string() + " is not a directory"
                                        : "directory " + directory.string() + " does not exist");
  if (::access(directory.c_str(), W_OK) != 0)
    throw InputError(path.string(), "directory " + directory.string() + " is not writable");
  // Names the rename would refuse at the end.
  const long nameMax = ::pathconf(directory.c_str(), _PC_NAME_MAX);
  if (nameMax > 0 && destination.filename().native().size() > size_t(nameMax))
    throw InputError(path.string(), "file name longer than the " + std::to_string(nameMax) +
                                        " bytes the file system allows");
  if (destination.native().size() >= PATH_MAX)
    throw InputError(path.string(), "path longer than the " + std::to_string(PATH_MAX - 1) +
                                        " bytes the system allows");
  // And the temporary file, made and removed: what the write will do first.
  const TemporaryFile probe(destination, path.string());
}

void checkNotAnInput(const std::filesystem::path& output,
                     const std::vector<std::filesystem::path>& inputs) {
  for (const std::filesystem::path& input : inputs) {
    std::error_code error;  // a path that does not exist is no input's
    if (std::filesystem::equivalent(output, input, error))
      throw InputError(output.string(),
                       "is an input of this run (" + input.string() + "): it would be overwritten");
  }
}

}  // namespace strad
