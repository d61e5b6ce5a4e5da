// An H.264 MP4 movie made by ffmpeg (Debian's ffmpeg package), fed raw 8-bit RGB frames through
// a pipe as they are rendered, so that no more than one frame is held. ffmpeg writes a
// temporary file in the system's temporary directory; finish() writes it to the destination
// whole or not at all (writeFileAtomically) and removes it, as does an interrupt.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <string>

#include "solver/render/image.h"
#include "solver/util/remove_on_signal.h"

namespace strad {

// Throws InputError(flag, ...) when no ffmpeg is on PATH, before anything is solved.
void requireFfmpeg(const std::string& flag);

class FfmpegVideo {
 public:
  // Starts ffmpeg for frames of width x height shown at rateNum / rateDen frames a second.
  // Throws InputError("ffmpeg", ...) when it cannot be started.
  FfmpegVideo(int width, int height, int rateNum, int rateDen);
  // Stops an unfinished ffmpeg and removes its files.
  ~FfmpegVideo();
  FfmpegVideo(const FfmpegVideo&) = delete;
  FfmpegVideo& operator=(const FfmpegVideo&) = delete;

  // Throws std::invalid_argument for a frame of another size, InputError("ffmpeg", its last
  // message) when ffmpeg has stopped.
  void addFrame(const Image8& frame);
  // Ends the stream, waits for ffmpeg and writes its movie to `destination`. Throws
  // InputError("ffmpeg", its last message) when ffmpeg failed.
  void finish(const std::filesystem::path& destination);

 private:
  // Throws InputError("ffmpeg", what and ffmpeg's last message, or what its status says).
  [[noreturn]] void fail(const std::string& what, int status) const;
  int stop();  // closes the pipe and reaps ffmpeg: its exit status, or -1

  int width_, height_;
  int pipe_ = -1;
  pid_t child_ = -1;
  std::filesystem::path movie_, log_;
  std::unique_ptr<RemoveOnSignal> removeMovie_;
};

}  // namespace strad
