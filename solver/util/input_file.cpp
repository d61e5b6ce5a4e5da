#include "solver/util/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "solver/util/error.h"

namespace strad {

namespace {

// What a file that is not a regular file is.
const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "a special file";
}

// Closes the descriptor whatever leaves the scope.
struct Descriptor {
  int fd;
  ~Descriptor() { ::close(fd); }
};

}  // namespace

std::string readInputFile(const std::filesystem::path& path,
                          const std::function<void(uint64_t)>& beforeReading) {
  const std::string where = path.string();
  // Non-blocking, so that opening a FIFO does not wait for a writer; the file's kind is then
  // read from the descriptor itself, not from a name that could change in between.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) throw InputError(where, "does not exist");
    throw InputError(where, std::string("cannot open: ") + std::strerror(errno));
  }
  const Descriptor descriptor{fd};
  struct stat status {};
  if (::fstat(fd, &status) != 0)
    throw InputError(where, std::string("cannot read: ") + std::strerror(errno));
  if (!S_ISREG(status.st_mode))
    throw InputError(where, std::string("is ") + kindOf(status.st_mode) + ", not a regular file");
  if (uint64_t(status.st_size) > kMaxInputFileBytes)
    throw InputError(where, "is larger than the 1 GiB an input may have");
  if (beforeReading) beforeReading(uint64_t(status.st_size));
  std::string bytes;
  bytes.resize(size_t(status.st_size));
  size_t done = 0;
  // A file that grows while it is read is read to its size when opened.
  while (done < bytes.size()) {
    const ssize_t got = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw InputError(where, std::string("cannot read: ") + std::strerror(errno));
    if (got == 0) break;
    done += size_t(got);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace strad
