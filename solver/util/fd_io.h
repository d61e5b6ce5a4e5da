// Whole reads and writes on file descriptors (pipes, files), through interrupted calls (EINTR):
// the loops atomic_file, child_process and the ffmpeg pipe share.
#pragma once

#include <string>
#include <string_view>

namespace strad {

// Writes all of `bytes`; returns 0, or the errno of the write that failed.
int writeAll(int fd, std::string_view bytes);

// Reads until the end of the stream, or a failed read, and returns what it read.
std::string readToEnd(int fd);

}  // namespace strad
