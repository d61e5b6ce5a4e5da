// Movies: the animated PNG writer against the PNG and APNG specifications (chunks, CRCs, sequence
// numbers, filters undone here, independently of the writer), `strad render --movie` against the
// still frames it renders one at a time, and the MP4 path through a stand-in ffmpeg that records
// what it is given.
#include <zlib.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "solver/render/animated_png.h"
#include "solver/render/image.h"
#include "tests/support.h"

using namespace strad;
namespace fs = std::filesystem;

namespace {

uint32_t readUint32(const std::string& bytes, size_t at) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | uint8_t(bytes[at + i]);
  return v;
}

// What a decoder reads from an APNG: its frames, and each frame's control fields.
struct DecodedMovie {
  uint32_t width = 0, height = 0, announcedFrames = 0;
  std::vector<uint32_t> sequence;  // the fcTL and fdAT sequence numbers, in file order
  std::vector<uint32_t> delayNum, delayDen;
  std::vector<Image8> frames;
};

// Undoes the PNG filters of an inflated frame (filter types 0 to 4, 3 bytes a pixel).
Image8 unfilter(const std::string& data, int width, int height) {
  Image8 image{width, height, std::vector<uint8_t>(size_t(width) * height * 3)};
  const size_t row = size_t(width) * 3;
  REQUIRE(data.size() == (row + 1) * height);
  for (int y = 0; y < height; ++y) {
    const int type = uint8_t(data[y * (row + 1)]);
    REQUIRE(type <= 4);
    for (size_t i = 0; i < row; ++i) {
      const int a = i >= 3 ? image.rgb[y * row + i - 3] : 0;
      const int b = y > 0 ? image.rgb[(y - 1) * row + i] : 0;
      const int c = y > 0 && i >= 3 ? image.rgb[(y - 1) * row + i - 3] : 0;
      const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
      const int predictors[] = {0, a, b, (a + b) / 2, pa <= pb && pa <= pc ? a : pb <= pc ? b : c};
      image.rgb[y * row + i] = uint8_t(uint8_t(data[y * (row + 1) + 1 + i]) + predictors[type]);
    }
  }
  return image;
}

std::string inflated(const std::string& compressed, size_t size) {
  std::string out(size, '\0');
  uLongf length = uLongf(size);
  REQUIRE(uncompress(reinterpret_cast<Bytef*>(out.data()), &length,
                     reinterpret_cast<const Bytef*>(compressed.data()),
                     uLong(compressed.size())) == Z_OK);
  REQUIRE(length == size);
  return out;
}

DecodedMovie decodeApng(const std::string& bytes) {
  REQUIRE(bytes.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  DecodedMovie movie;
  std::string pending;  // the compressed data of the frame being read
  const auto flush = [&] {
    if (pending.empty()) return;
    const size_t size = (size_t(movie.width) * 3 + 1) * movie.height;
    movie.frames.push_back(unfilter(inflated(pending, size), int(movie.width), int(movie.height)));
    pending.clear();
  };
  std::vector<std::string> order;
  for (size_t at = 8; at < bytes.size();) {
    const uint32_t length = readUint32(bytes, at);
    const std::string type = bytes.substr(at + 4, 4), data = bytes.substr(at + 8, length);
    const std::string typed = bytes.substr(at + 4, 4 + length);
    REQUIRE(readUint32(bytes, at + 8 + length) ==
            crc32(0, reinterpret_cast<const Bytef*>(typed.data()), uInt(typed.size())));
    order.push_back(type);
    if (type == "IHDR") {
      movie.width = readUint32(data, 0);
      movie.height = readUint32(data, 4);
      CHECK(data.substr(8) == std::string("\x08\x02\x00\x00\x00", 5));
    } else if (type == "acTL") {
      movie.announcedFrames = readUint32(data, 0);
    } else if (type == "fcTL") {
      flush();
      movie.sequence.push_back(readUint32(data, 0));
      CHECK(readUint32(data, 4) == movie.width);  // whole frames
      CHECK(readUint32(data, 8) == movie.height);
      CHECK(readUint32(data, 12) == 0);
      CHECK(readUint32(data, 16) == 0);
      movie.delayNum.push_back((uint8_t(data[20]) << 8) | uint8_t(data[21]));
      movie.delayDen.push_back((uint8_t(data[22]) << 8) | uint8_t(data[23]));
    } else if (type == "IDAT") {
      pending += data;
    } else if (type == "fdAT") {
      movie.sequence.push_back(readUint32(data, 0));
      pending += data.substr(4);
    }
    at += 12 + length;
  }
  flush();
  REQUIRE(order.size() >= 4);
  CHECK(order[0] == "IHDR");
  CHECK(order[1] == "acTL");  // before any image data
  CHECK(order[2] == "fcTL");  // the default image is the first frame
  CHECK(order[3] == "IDAT");
  CHECK(order.back() == "IEND");
  return movie;
}

// A frame whose every byte depends on its position and on k.
Image8 pattern(int width, int height, int k) {
  Image8 image{width, height, {}};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) image.rgb.push_back(uint8_t(x * 7 + y * 13 + c * 50 + k * 90));
  return image;
}

std::string frameArguments(const std::string& scene, const std::string& size = "16 --height 12") {
  return "'" + test::sceneFile(scene) + "' --width " + size + " --eps 0.05 --threads 1 ";
}

}  // namespace

TEST_CASE("animated PNG: three known frames decode back, in order, with their delay",
          "[render][movie]") {
  const int width = 7, height = 5;  // odd sides, rows shorter than a filter's reach
  AnimatedPng movie(width, height, 3, 40, 1000);
  for (int k = 0; k < 3; ++k) movie.addFrame(pattern(width, height, k));
  CHECK_THROWS_AS(movie.addFrame(pattern(width, height, 3)), std::logic_error);
  CHECK_THROWS_AS(AnimatedPng(width, height, 1, 40, 1000).addFrame(pattern(6, height, 0)),
                  std::invalid_argument);
  CHECK_THROWS_AS(AnimatedPng(width, height, 2, 40, 1000).bytes(), std::logic_error);

  const std::string bytes = movie.bytes();
  CHECK(bytes.size() <= AnimatedPng::boundBytes(width, height, 3));
  const DecodedMovie decoded = decodeApng(bytes);
  CHECK(decoded.width == uint32_t(width));
  CHECK(decoded.height == uint32_t(height));
  CHECK(decoded.announcedFrames == 3);
  CHECK(decoded.sequence == std::vector<uint32_t>{0, 1, 2, 3, 4});  // fcTL, IDAT, fcTL, fdAT...
  CHECK(decoded.delayNum == std::vector<uint32_t>(3, 40));
  CHECK(decoded.delayDen == std::vector<uint32_t>(3, 1000));
  REQUIRE(decoded.frames.size() == 3);
  for (int k = 0; k < 3; ++k) CHECK(decoded.frames[k].rgb == pattern(width, height, k).rgb);

  // A viewer without APNG support shows the first frame (libpng reads it as a plain PNG).
  const test::TempDir dir;
  test::writeFile(dir / "movie.png", bytes);
  CHECK(readPng(dir / "movie.png").rgb == pattern(width, height, 0).rgb);
}

TEST_CASE("strad render --movie: each frame as its still, on one colour scale", "[render][movie]") {
  const test::TempDir dir, logs;
  const std::string scene = frameArguments("analytic/blocker-crossing.json") + "--exposure 2 ";
  const fs::path movie = dir / "movie.png";
  // Frames before, inside and after the blocker's crossing (10 to 14 of 40), out of order.
  REQUIRE(test::runStrad(
              "render " + scene + "--side-by-side --frame 20,3,12 --movie '" + movie.string() + "'",
              logs)
              .exitCode == 0);
  const DecodedMovie decoded = decodeApng(test::readFile(movie));
  REQUIRE(decoded.frames.size() == 3);
  CHECK(decoded.announcedFrames == 3);
  CHECK(decoded.width == uint32_t(sideBySideWidth(16)));
  CHECK(decoded.height == 12);
  // The scene lasts 40 frames over 4 s: 100 ms a frame.
  CHECK(decoded.delayNum == std::vector<uint32_t>(3, 100));
  const int frames[] = {20, 3, 12};
  for (int i = 0; i < 3; ++i) {
    INFO("frame " << frames[i]);
    const fs::path still = dir / ("still-" + std::to_string(frames[i]) + ".png");
    REQUIRE(test::runStrad("render " + scene + "--side-by-side --frame " +
                               std::to_string(frames[i]) + " --out '" + still.string() + "'",
                           logs)
                .exitCode == 0);
    CHECK(decoded.frames[i].rgb == readPng(still).rgb);
  }
  // The shadowed frame differs from the others: the movie shows the change.
  CHECK(decoded.frames[2].rgb != decoded.frames[1].rgb);
}

TEST_CASE("strad render --movie: every frame unless --frame, ranges in --frame",
          "[render][movie]") {
  const test::TempDir dir, logs;
  const std::string scene = frameArguments("analytic/static-room.json") + "--mode spacetime ";
  const fs::path all = dir / "all.png", range = dir / "range.png";
  REQUIRE(test::runStrad("render " + scene + "--movie '" + all.string() + "'", logs).exitCode == 0);
  const DecodedMovie whole = decodeApng(test::readFile(all));
  REQUIRE(whole.frames.size() == 10);  // the room's 10 frames
  // Nothing moves and the exposure is fixed: every frame is the same image.
  for (const Image8& frame : whole.frames) CHECK(frame.rgb == whole.frames[0].rgb);
  REQUIRE(
      test::runStrad("render " + scene + "--frame 0-2,7-8 --movie '" + range.string() + "'", logs)
          .exitCode == 0);
  CHECK(decodeApng(test::readFile(range)).frames.size() == 5);
}

TEST_CASE("strad render --movie FILE.mp4 pipes every frame to ffmpeg, and says when it cannot",
          "[render][movie]") {
  const test::TempDir dir, logs, bin, tmp;
  const std::string scene = frameArguments("analytic/blocker-crossing.json") + "--mode static ";
  const fs::path movie = dir / "movie.mp4";
  const std::string run = "render " + scene + "--frame 0-3 --movie '" + movie.string() + "'";
  // A stand-in ffmpeg: records its arguments and the bytes it is fed, writes its last argument.
  test::writeFile(bin / "ffmpeg", "#!/bin/sh\necho \"$@\" > '" + (dir / "args.txt").string() +
                                      "'\ncat > '" + (dir / "frames.raw").string() +
                                      "'\nfor last; do :; done\necho movie > \"$last\"\n");
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const std::string env =
      "TMPDIR='" + tmp.path().string() + "' PATH='" + bin.path().string() + ":/usr/bin:/bin' ";
  REQUIRE(test::runStrad(run, logs, env).exitCode == 0);
  CHECK(test::readFile(movie) == "movie\n");
  CHECK(fs::file_size(dir / "frames.raw") == 4 * 16 * 12 * 3);  // 4 frames of 16 x 12, RGB
  const std::string args = test::readFile(dir / "args.txt");
  CHECK(args.find("-f rawvideo -pix_fmt rgb24 -video_size 16x12 -framerate 1000/100") !=
        std::string::npos);
  CHECK(fs::is_empty(tmp.path()));  // ffmpeg's output and log are gone

  // An ffmpeg that fails: its message, exit 2, and no movie.
  test::writeFile(bin / "ffmpeg",
                  "#!/bin/sh\ncat > /dev/null\necho 'Unknown encoder' >&2\nexit 1\n");
  fs::remove(movie);
  const test::Run failed = test::runStrad(run, logs, env);
  CHECK(failed.exitCode == 2);
  CHECK(failed.err == "error: ffmpeg: it failed to write the movie: Unknown encoder\n");
  CHECK_FALSE(fs::exists(movie));
  CHECK(fs::is_empty(tmp.path()));

  // No ffmpeg on PATH: exit 2 before solving; an animated PNG still works.
  const std::string noFfmpeg = "PATH='" + tmp.path().string() + "' ";
  const test::Run missing = test::runStrad(run, logs, noFfmpeg);
  CHECK(missing.exitCode == 2);
  CHECK(missing.errLines() == 1);
  CHECK(missing.err.rfind("error: --movie: an MP4 movie needs ffmpeg", 0) == 0);
  CHECK_FALSE(fs::exists(movie));
  const fs::path png = dir / "movie.png";
  CHECK(test::runStrad("render " + scene + "--frame 0-3 --movie '" + png.string() + "'", logs,
                       noFfmpeg)
            .exitCode == 0);
  CHECK(decodeApng(test::readFile(png)).frames.size() == 4);
}

TEST_CASE("strad render --movie: bad movies are exit 2, one too large is exit 3",
          "[render][movie]") {
  const test::TempDir dir, logs;
  const std::string scene = frameArguments("analytic/blocker-crossing.json") + "--mode static ";
  const std::string movie = "'" + (dir / "m.png").string() + "' ";
  const std::string bad[] = {
      "--movie '" + (dir / "m.gif").string() + "'",
      "--movie " + movie + "--out '" + (dir / "still.png").string() + "'",
      "--movie " + movie + "--frame 5-3",
      "--movie " + movie + "--frame 1-2,2",
      "--movie " + movie + "--frame 38-40",
  };
  for (const std::string& arguments : bad) {
    INFO(arguments);
    const test::Run run = test::runStrad("render " + scene + arguments, logs);
    CHECK(run.exitCode == 2);
    CHECK(run.errLines() == 1);
  }
  // 40 frames of 2000 x 2000 pixels: some 480 MB of movie at most, beyond 100 MB.
  const test::Run large = test::runStrad(
      "render " + frameArguments("analytic/blocker-crossing.json", "2000 --height 2000") +
          "--mode static --max-memory 100M --movie " + movie,
      logs);
  CHECK(large.exitCode == 3);
  CHECK(large.err.find("the animated PNG of 40 frames") != std::string::npos);
  CHECK(fs::is_empty(dir.path()));
}
