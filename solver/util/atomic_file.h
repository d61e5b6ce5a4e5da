// Writing an output file whole or not at all (SPEC section 4), for reports and images alike.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace strad {

// Writes `bytes` to `path`. A regular file (or a new one) is written to a temporary name in the
// same directory, fsync'ed and renamed over it, so a reader sees the old file or the whole new
// one; the temporary file is removed on failure and on SIGINT, SIGTERM or SIGHUP during the
// write (RemoveOnSignal). The temporary name is the destination's (its first bytes, so that it
// fits the directory's limit on names), ".tmp.", the process id and, when that name is taken
// (left by an earlier process of the same id), ".1", ".2" and so on. A symlink, or a chain of
// them, is followed: the file at its end is replaced and the links stay. A device or a FIFO is
// written straight through, never replaced. Throws ResourceError when the output has no room
// (ENOSPC, EDQUOT, EFBIG: a full disk or quota, the file size limit), else InputError(path,
// reason).
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// The same, written in parts: for an output too large to hold in memory first (a solution
// file). Nothing is at `path` until commit() (for a regular file); a writer destroyed without
// it leaves the old file as it was. Throws as writeFileAtomically, each at the step that fails.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(const std::filesystem::path& path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view bytes);
  void commit();

 private:
  struct Output;
  std::string shownName_;
  std::unique_ptr<Output> output_;  // none once committed
};

// Writes `bytes` to stdout (after what std::cout holds) and flushes it. Throws as a write to a
// file does: ResourceError when stdout has no room (a full disk, /dev/full, the file size
// limit), else InputError("stdout", reason), as for a closed pipe.
void writeStdout(std::string_view bytes);

// Flushes and closes stdout at the end of a command, throwing as writeStdout does: some file
// systems (NFS) report a failed write only when the file is closed. A stdout closed from the
// start (>&-) is no failure when nothing was written to it. Nothing may go to stdout after.
void closeStdout();

// Throws InputError(path, reason) when a file obviously cannot be written there (its directory
// does not exist or is not writable, it is a directory, its name or path is too long, or the
// temporary file cannot be made beside it: made and removed to see), so a long solve is not
// wasted.
void checkWritable(const std::filesystem::path& path);

// Throws InputError(output, reason) when `output` is one of `inputs` (the same file, through
// any link: std::filesystem::equivalent), which writing would destroy.
void checkNotAnInput(const std::filesystem::path& output,
                     const std::vector<std::filesystem::path>& inputs);

}  // namespace strad
