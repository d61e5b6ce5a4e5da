#include "solver/render/ffmpeg_video.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "solver/util/atomic_file.h"
#include "solver/util/child_process.h"
#include "solver/util/error.h"
#include "solver/util/fd_io.h"

extern char** environ;

namespace strad {

namespace {

// The directories of $PATH holding an executable `name`, the first one; empty when none does.
std::string findOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// The last line ffmpeg wrote to its log, or what its exit status says.
std::string lastLine(const std::filesystem::path& log, int status) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  if (!last.empty()) return last;
  return status < 0 ? "it stopped by a signal" : "it exited with status " + std::to_string(status);
}

// A file name in the temporary directory, unique to this process and this movie.
std::filesystem::path temporaryName(const std::string& suffix) {
  static int movies = 0;
  return std::filesystem::temp_directory_path() /
         ("strad-movie-" + std::to_string(getpid()) + "-" + std::to_string(movies++) + suffix);
}

}  // namespace

void requireFfmpeg(const std::string& flag) {
  if (findOnPath("ffmpeg").empty())
    throw InputError(flag,
                     "an MP4 movie needs ffmpeg (Debian's ffmpeg package), which is not on "
                     "PATH; a .png movie (animated PNG) needs nothing else");
}

FfmpegVideo::FfmpegVideo(int width, int height, int rateNum, int rateDen)
    : width_(width), height_(height), movie_(temporaryName(".mp4")), log_(movie_) {
  log_.replace_extension(".log");
  removeMovie_ = std::make_unique<RemoveOnSignal>(movie_.string());
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw InputError("ffmpeg", std::strerror(errno));
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(rateNum) + "/" + std::to_string(rateDen);
  // H.264 in yuv420p, which every player reads, needs even sides: pad by one black line.
  const std::vector<std::string> args = {"ffmpeg",
                                         "-hide_banner",
                                         "-loglevel",
                                         "error",
                                         "-y",
                                         "-f",
                                         "rawvideo",
                                         "-pix_fmt",
                                         "rgb24",
                                         "-video_size",
                                         size,
                                         "-framerate",
                                         rate,
                                         "-i",
                                         "pipe:0",
                                         "-vf",
                                         "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                         "-c:v",
                                         "libx264",
                                         "-pix_fmt",
                                         "yuv420p",
                                         "-f",
                                         "mp4",
                                         movie_.string()};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const int spawned = posix_spawnp(&child_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (spawned != 0) {
    close(fds[1]);
    child_ = -1;
    throw InputError("ffmpeg", std::string("cannot be started: ") + std::strerror(spawned));
  }
  pipe_ = fds[1];
}

FfmpegVideo::~FfmpegVideo() {
  if (child_ > 0) kill(child_, SIGTERM);
  stop();
  std::error_code ignored;
  std::filesystem::remove(movie_, ignored);
  std::filesystem::remove(log_, ignored);
}

int FfmpegVideo::stop() {
  if (pipe_ >= 0) close(pipe_);
  pipe_ = -1;
  if (child_ <= 0) return -1;
  const int status = waitForChild(child_);
  child_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void FfmpegVideo::fail(const std::string& what, int status) const {
  throw InputError("ffmpeg", what + ": " + lastLine(log_, status));
}

void FfmpegVideo::addFrame(const Image8& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument("ffmpeg video: a frame of another size");
  const std::string_view bytes(reinterpret_cast<const char*>(frame.rgb.data()), frame.rgb.size());
  if (writeAll(pipe_, bytes) != 0) fail("it stopped reading the frames", stop());
}

void FfmpegVideo::finish(const std::filesystem::path& destination) {
  if (const int status = stop(); status != 0) fail("it failed to write the movie", status);
  std::stringstream bytes;
  bytes << std::ifstream(movie_, std::ios::binary).rdbuf();
  // Its own temporary file and signal handlers go before writeFileAtomically sets up its own.
  std::filesystem::remove(movie_);
  removeMovie_.reset();
  writeFileAtomically(destination, bytes.str());
}

}  // namespace strad
