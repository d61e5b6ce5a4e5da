// Rendering the solution: pixels against analytic radiosity and against the hierarchy's leaves
// found by brute force, the lookup on hand-built hierarchies, the bilinear inversion, PNG
// round trips and `strad render`'s errors.
#include <catch2/catch.hpp>
#include <filesystem>
#include <limits>
#include <set>

#include "baseline/frame_by_frame.h"
#include "solver/accel/ray_caster.h"
#include "solver/analysis/radiosity_lookup.h"
#include "solver/render/image.h"
#include "solver/render/pinhole_camera.h"
#include "solver/render/renderer.h"
#include "solver/scene/scene_builder.h"
#include "solver/util/error.h"
#include "tests/support.h"

using namespace strad;
namespace fs = std::filesystem;

namespace {

// One frame solved as the frame-by-frame baseline does, kept alive for rendering.
struct SolvedFrame {
  Scene scene;
  SolveSetup setup;
  std::unique_ptr<HierarchicalSolver> solver;

  SolvedFrame(const std::string& analyticScene, const SolverSettings& settings, int frame)
      : scene(test::analyticScene(analyticScene)),
        setup(scene, settings),
        solver(solveOneFrame(setup, frame)) {}
};

void requireCloseBytes(const uint8_t* pixel, uint8_t expected) {
  for (int c = 0; c < 3; ++c) REQUIRE(std::abs(int(pixel[c]) - int(expected)) <= 1);
}

// Pixels seen on a receiver square over x, z in [0, 1] in the plane y = planeY at `frame`.
struct ReceiverCheck {
  int pixels = 0;
  std::set<float> values;  // distinct leaf radiosities seen
};

// Renders `frame` from below the receiver and checks every pixel whose ray meets the receiver
// (intersected here with its plane) against the leaf that holds the point, found by testing
// every leaf's world polygon at that frame.
ReceiverCheck checkReceiverPixels(const Hierarchy& h, uint32_t receiver, int frame, double planeY) {
  Camera camera;
  camera.position = Vec3(0.5, 0.1, 0.4);
  camera.lookAt = Vec3(0.5, planeY, 0.5);
  camera.up = Vec3(0, 0, 1);
  camera.fovDegrees = 100;
  const int width = 48, height = 36;
  const Image image = renderRadiosity(h, camera, frame, {width, height, false});

  std::vector<uint32_t> leaves;
  for (uint32_t e = 0; e < h.size(); ++e)
    if (h[e].isLeaf() && h.faceOf(e) == receiver && h[e].frameBegin <= frame &&
        frame < h[e].frameEnd)
      leaves.push_back(e);
  const PinholeCamera pinhole(camera, width, height);
  ReceiverCheck check;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Ray ray = pinhole.rayThrough(x, y);
      if (ray.direction.y <= 0) continue;
      const Vec3 p = ray.origin + ((planeY - ray.origin.y) / ray.direction.y) * ray.direction;
      if (p.x < 0 || p.x > 1 || p.z < 0 || p.z > 1) continue;
      uint32_t holder = kNoElement;
      bool nearEdge = false;
      for (uint32_t e : leaves) {
        const Polygon q = h.polygonAt(e, frame);
        double x0 = 2, x1 = -1, z0 = 2, z1 = -1;
        for (int i = 0; i < 4; ++i) {
          x0 = std::min(x0, q.vertices[i].x), x1 = std::max(x1, q.vertices[i].x);
          z0 = std::min(z0, q.vertices[i].z), z1 = std::max(z1, q.vertices[i].z);
        }
        const double inside = std::min({p.x - x0, x1 - p.x, p.z - z0, z1 - p.z});
        if (std::abs(inside) < 1e-5) nearEdge = true;
        if (inside > 0) holder = e;
      }
      if (nearEdge) continue;
      REQUIRE(holder != kNoElement);
      ++check.pixels;
      const Rgb expected = h[holder].radiosity;
      check.values.insert(expected.x);
      for (int c = 0; c < 3; ++c) REQUIRE(image.at(x, y)[c] == expected[c]);
    }
  return check;
}

}  // namespace

TEST_CASE("tone mapping: exposure, clamp, sRGB encoding", "[render]") {
  CHECK(toneMap(0.0f, 1.0f) == 0);
  CHECK(toneMap(-3.0f, 1.0f) == 0);
  CHECK(toneMap(1.0f, 1.0f) == 255);
  CHECK(toneMap(7.0f, 1.0f) == 255);
  CHECK(toneMap(std::nanf(""), 1.0f) == 0);
  // sRGB(0.5) = 1.055 * 0.5^(1/2.4) - 0.055 = 0.73536, 187.5 of 255; the linear toe below
  // 0.0031308: 12.92 * 0.002 * 255 = 6.6.
  CHECK(toneMap(2.0f, 0.25f) == 188);
  CHECK(toneMap(0.002f, 1.0f) == 7);
}

TEST_CASE("PNG round trip, written atomically", "[render]") {
  const test::TempDir dir;
  Image8 image;
  image.width = 7;
  image.height = 5;
  for (int i = 0; i < 7 * 5 * 3; ++i) image.rgb.push_back(uint8_t((i * 37) % 256));
  writePng(image, dir / "a.png");
  const Image8 back = readPng(dir / "a.png");
  CHECK(back.width == 7);
  CHECK(back.height == 5);
  CHECK(back.rgb == image.rgb);
  // Nothing but the image is left in the directory.
  CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);

  CHECK_THROWS_AS(writePng(image, dir / "missing" / "a.png"), InputError);
  CHECK_THROWS_AS(readPng(dir / "none.png"), InputError);
  std::ofstream(dir / "bad.png") << "not a png";
  CHECK_THROWS_AS(readPng(dir / "bad.png"), InputError);
}

TEST_CASE("side by side: a, b and the scaled difference", "[render]") {
  Image a(3, 2, Rgb(1.0f)), b(3, 2, Rgb(0.5f));
  b.at(1, 1) = Rgb(1.0f, 0.25f, 2.0f);
  const Image panel = composeSideBySide(a, b, 4.0f);
  REQUIRE(panel.height() == 2);
  const int gap = (panel.width() - 9) / 2;
  REQUIRE(gap > 0);  // the panels are separated by black gaps
  REQUIRE(panel.width() == 9 + 2 * gap);
  CHECK(panel.at(0, 0) == Rgb(1.0f));
  CHECK(panel.at(3 + gap + 1, 1) == Rgb(1.0f, 0.25f, 2.0f));
  CHECK(panel.at(6 + 2 * gap, 0) == Rgb(2.0f));                  // |1 - 0.5| * 4
  CHECK(panel.at(6 + 2 * gap + 1, 1) == Rgb(0.0f, 3.0f, 4.0f));  // |1 - b| * 4
  CHECK(panel.at(3, 0) == Rgb(0.0f));
  CHECK_THROWS(composeSideBySide(a, Image(2, 2), 1.0f));
}

TEST_CASE("face parameters: the bilinear map inverted on a trapezoid", "[render]") {
  Polygon trapezoid;
  trapezoid.count = 4;
  trapezoid.vertices = {Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(2, 1, 0), Vec3(0.5, 1, 0)};
  for (Vec2 uv : {Vec2(0.1, 0.2), Vec2(0.9, 0.7), Vec2(0.5, 0.5), Vec2(0.0, 1.0)}) {
    const auto& v = trapezoid.vertices;
    const Vec3 p = (1 - uv.x) * (1 - uv.y) * v[0] + uv.x * (1 - uv.y) * v[1] + uv.x * uv.y * v[2] +
                   (1 - uv.x) * uv.y * v[3];
    // Started from the piecewise-linear guess a triangle half would give.
    const Vec2 found = faceParameterOf(trapezoid, p, Vec2(0.5, 0.5));
    CHECK(found.x == Approx(uv.x).margin(1e-12));
    CHECK(found.y == Approx(uv.y).margin(1e-12));
  }
  Polygon triangle;
  triangle.count = 3;
  triangle.vertices = {Vec3(1, 0, 0), Vec3(1, 2, 0), Vec3(1, 0, 4), Vec3(0)};
  const Vec2 found = faceParameterOf(triangle, Vec3(1, 0.5, 1), Vec2(0));
  CHECK(found.x == Approx(0.25));
  CHECK(found.y == Approx(0.25));
}

TEST_CASE("the ray caster refuses a ray Embree would abort on, and traces one at its edge",
          "[render]") {
  const Scene scene = test::analyticScene("parallel-squares");
  const Placement placement(scene);
  const RayCaster caster(placement, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec3 down(0, -1, 0);
  // Non-finite, or finite in single precision but beyond the 1.8e18 Embree asserts rays within.
  const Ray bad[] = {{Vec3(nan, 0, 0), down},
                     {Vec3(0.5, 1e19, 0.5), down},
                     {Vec3(0.5, 0.5, -3e38), down},
                     {Vec3(0.5, 0.5, 0.5), Vec3(0, -1e19, 0)}};
  for (const Ray& ray : bad) {
    INFO(ray.origin.x << " " << ray.origin.y << " " << ray.origin.z);
    CHECK_THROWS_AS(caster.intersect(ray), std::invalid_argument);
  }
  // From 1e18 m above, straight down onto the squares: still within Embree's range.
  const auto hit = caster.intersect({Vec3(0.5, 1e18, 0.5), down});
  CHECK(hit.has_value());
}

TEST_CASE("lookup: a hand-built hierarchy, split in time and space", "[render]") {
  SceneBuilder builder("hand", 4, 1.0);
  const uint32_t m = builder.material("grey", 0.5);
  builder.object("square").quad(m, {0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0});
  builder.object("triangle").triangle(m, {0, 0, 1}, {1, 0, 1}, {0, 1, 1});
  const Scene scene = builder.build();
  const Placement placement(scene);
  Hierarchy h(placement, FrameWindow{0, 4});
  const uint32_t early = h.splitInTime(0);  // frames [0, 2) and [2, 4)
  REQUIRE(h[early].frameEnd == 2);
  const uint32_t quarters = h.splitInSpace(early);
  for (uint32_t i = 0; i < 4; ++i) h[quarters + i].radiosity = Rgb(float(i + 1));
  h[early + 1].radiosity = Rgb(9.0f);
  const uint32_t pieces = h.splitInSpace(1);
  for (uint32_t i = 0; i < 4; ++i) h[pieces + i].radiosity = Rgb(float(10 * (i + 1)));

  const RadiosityLookup lookup(h);
  // Child i of the unit square: 0 at (0, 0), 1 at (1, 0), 2 at (1, 1), 3 at (0, 1).
  const Vec2 inQuarter[4] = {{0.2, 0.3}, {0.8, 0.1}, {0.6, 0.9}, {0.4, 0.6}};
  for (int frame = 0; frame < 4; ++frame)
    for (int i = 0; i < 4; ++i) {
      INFO("frame " << frame << ", quarter " << i);
      CHECK(lookup.radiosity(0, inQuarter[i], frame).x == (frame < 2 ? float(i + 1) : 9.0f));
      CHECK(lookup.leafAt(0, inQuarter[i], frame).element ==
            (frame < 2 ? quarters + uint32_t(i) : early + 1));
    }
  // Triangle children: at the corners (0, 0), (1, 0), (0, 1), and the inverted centre.
  const Vec2 inPiece[4] = {{0.1, 0.1}, {0.7, 0.1}, {0.1, 0.7}, {0.3, 0.3}};
  for (int i = 0; i < 4; ++i) CHECK(lookup.radiosity(1, inPiece[i], 3).x == float(10 * (i + 1)));
  // On a shared edge and at a shared corner one of the touching children answers, every time.
  const uint32_t onEdge = lookup.leafAt(0, {0.5, 0.25}, 0).element;
  CHECK((onEdge == quarters || onEdge == quarters + 1));
  CHECK(lookup.leafAt(0, {0.5, 0.25}, 0).element == onEdge);
  // Rounding just outside the face still finds the nearest leaf.
  CHECK(lookup.radiosity(0, {1.0 + 1e-7, -1e-7}, 0).x == 2.0f);
  CHECK_THROWS_AS(lookup.radiosity(0, {0.5, 0.5}, 4), std::out_of_range);
  CHECK_THROWS_AS(lookup.radiosity(2, {0.5, 0.5}, 0), std::out_of_range);

  SECTION("smooth: bilinear between corner means of the touching leaves") {
    // The four quarters have equal areas; the corners of quarter 0 see (0, 0): quarter 0
    // alone, 1; (0.5, 0): quarters 0 and 1, 1.5; the centre: all four, 2.5; (0, 0.5): quarters
    // 0 and 3, 2.5.
    CHECK(lookup.smoothRadiosity(0, {0.0, 0.0}, 1).x == Approx(1.0));
    CHECK(lookup.smoothRadiosity(0, {0.5, 0.5}, 1).x == Approx(2.5));
    CHECK(lookup.smoothRadiosity(0, {0.25, 0.25}, 1).x == Approx((1 + 1.5 + 2.5 + 2.5) / 4.0));
    // Continuous across the edge between quarters 0 and 1.
    CHECK(lookup.smoothRadiosity(0, {0.5 - 1e-9, 0.2}, 0).x ==
          Approx(lookup.smoothRadiosity(0, {0.5 + 1e-9, 0.2}, 0).x).epsilon(1e-6));
    // A leaf alone on its face is constant.
    CHECK(lookup.smoothRadiosity(0, {0.3, 0.8}, 3).x == Approx(9.0));
    // Triangle corner (0, 0): only piece 0 touches it; the midpoint (0.5, 0) of the long edge:
    // pieces 0, 1 and the centre 3, all of equal area.
    CHECK(lookup.smoothRadiosity(1, {0.0, 0.0}, 0).x == Approx(10.0));
    CHECK(lookup.smoothRadiosity(1, {0.5, 0.0}, 0).x == Approx((10 + 20 + 40) / 3.0));
  }
}

TEST_CASE("render: the furnace shows B = 2 in every pixel", "[render]") {
  SolverSettings settings;
  settings.minArea = 0.01;
  SolvedFrame solved("furnace-0.5", settings, 0);
  for (bool smooth : {false, true}) {
    INFO("smooth " << smooth);
    const Image image =
        renderRadiosity(solved.solver->hierarchy(), *solved.scene.camera, 0, {40, 30, smooth});
    const Image8 pixels = toneMap(image, 0.25f);
    const uint8_t expected = toneMap(2.0f, 0.25f);
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 40; ++x) requireCloseBytes(pixels.at(x, y), expected);
  }
}

TEST_CASE("render: receiver pixels show the leaf found by brute force", "[render]") {
  SolverSettings settings;
  settings.eps = 0.002;
  SolvedFrame solved("parallel-squares", settings, 0);
  const ReceiverCheck check = checkReceiverPixels(solved.solver->hierarchy(), 1, 0, 1.0);
  CHECK(check.pixels > 200);
  CHECK(check.values.size() >= 3);  // the receiver's refinement shows
}

TEST_CASE("render: a space-time hierarchy at each frame, the receiver moving", "[render]") {
  // Parallel squares whose receiver rises from y = 1 to 1.5 over frames 0 to 3 (t = 0 to 3).
  SceneBuilder builder("rising", 4, 4.0);
  const uint32_t emitter = builder.material("emitter", 0.0, 2.0);
  const uint32_t receiver = builder.material("receiver", 0.5);
  builder.object("emitter").quad(emitter, {0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0});
  Pose top;
  top.translation = Vec3(0, 0.5, 0);
  builder.object("receiver", Motion({{0.0, Pose{}}, {3.0, top}}))
      .quad(receiver, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}, {0, 1, 0});
  SolverSettings settings;
  settings.eps = 0.002;
  // Constant leaves, so that each pixel shows its leaf's value (the linear basis's line at the
  // frame is radiosity_lookup_test's).
  settings.timeBasis = TimeBasis::Constant;
  const Scene scene = builder.build();
  const SolveSetup setup(scene, settings);
  HierarchicalSolver solver(setup.placement(), setup.oracle(), setup.settings(Mode::SpaceTime),
                            FrameWindow{0, 4});
  solver.solve();
  std::set<float> allValues;
  for (int frame = 0; frame < 4; ++frame) {
    INFO("frame " << frame);
    const ReceiverCheck check = checkReceiverPixels(solver.hierarchy(), 1, frame, 1 + frame / 6.0);
    CHECK(check.pixels > 80);
    allValues.insert(check.values.begin(), check.values.end());
  }
  CHECK(allValues.size() >= 3);
  // The receiver's radiosity falls as it rises: the solution holds more than one time range.
  bool splitInTime = false;
  for (uint32_t e = 0; e < solver.hierarchy().size(); ++e)
    splitInTime = splitInTime || solver.hierarchy()[e].split == Split::Time;
  CHECK(splitInTime);
}

TEST_CASE("strad render: a PNG, and errors as one line with exit code 2", "[render]") {
  const test::TempDir dir, logs;
  const auto run = [&logs](const std::string& arguments) {
    return test::runStrad("render " + arguments, logs);
  };
  const std::string squares =
      "'" + test::sceneFile("analytic/parallel-squares.json") + "' --mode static ";
  const std::string out = (dir / "out.png").string();

  REQUIRE(
      run(squares + "--frame 0 --width 16 --height 12 --eps 0.05 --out '" + out + "'").exitCode ==
      0);
  const Image8 png = readPng(out);
  CHECK(png.width == 16);
  CHECK(png.height == 12);

  test::writeFile(dir / "blind.json", R"({"format": "strad-scene/1", "name": "blind",
             "materials": {"m": {"reflectance": [0.5, 0.5, 0.5], "emission": [1, 1, 1]}},
             "objects": [{"name": "q", "material": "m", "shape": {"type": "quad",
               "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}}]})");
  const std::string bad[] = {
      "'" + (dir / "blind.json").string() + "' --mode static --frame 0 --out '" + out + "'",
      squares + "--frame 1 --out '" + out + "'",
      squares + "--frame 0 --width 0 --out '" + out + "'",
      squares + "--frame 0 --height 100000 --out '" + out + "'",
      squares + "--frame 0 --exposure -1 --out '" + out + "'",
      squares + "--frame 0 --out '" + (dir / "no" / "such" / "dir.png").string() + "'",
      squares + "--frame 0 --out '" + dir.path().string() + "'",
      squares + "--out '" + out + "'",
      "'" + test::sceneFile("analytic/parallel-squares.json") + "' --frame 0 --out '" + out + "'",
  };
  for (const std::string& arguments : bad) {
    INFO(arguments);
    const test::Run result = run(arguments);
    CHECK(result.exitCode == 2);
    const std::string& message = result.err;
    INFO(message);
    CHECK(message.rfind("error: ", 0) == 0);
    CHECK(std::count(message.begin(), message.end(), '\n') == 1);
  }
  // Failed runs left the earlier image alone and no temporary files.
  CHECK(readPng(out).rgb == png.rgb);
  for (const auto& entry : fs::directory_iterator(dir.path()))
    CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
}

TEST_CASE("strad render --side-by-side: static | spacetime | difference, several frames",
          "[render]") {
  const test::TempDir dir, logs;
  const std::string scene = "'" + test::sceneFile("analytic/blocker-crossing.json") +
                            "' --width 16 --height 12 --eps 0.05 --threads 1 --exposure 2 ";
  const auto render = [&](const std::string& arguments) {
    return test::runStrad("render " + scene + arguments, logs).exitCode;
  };
  const std::string pattern = (dir / "both-{frame}.png").string();
  REQUIRE(render("--side-by-side --frame 12,3 --out '" + pattern + "'") == 0);
  for (int frame : {3, 12}) {
    INFO("frame " << frame);
    const std::string k = std::to_string(frame);
    const std::string alone = (dir / ("static-" + k + ".png")).string();
    const std::string spaceTime = (dir / ("spacetime-" + k + ".png")).string();
    REQUIRE(render("--mode static --frame " + k + " --out '" + alone + "'") == 0);
    REQUIRE(render("--mode spacetime --frame " + k + " --out '" + spaceTime + "'") == 0);
    const Image8 a = readPng(alone), b = readPng(spaceTime);
    const Image8 both = readPng((dir / ("both-" + k + ".png")).string());
    REQUIRE(both.height == 12);
    const int gap = (both.width - 3 * 16) / 2;
    REQUIRE(gap > 0);
    REQUIRE(both.width == 3 * 16 + 2 * gap);
    int lit = 0, background = 0;
    for (int y = 0; y < 12; ++y) {
      for (int x = 0; x < 16; ++x) {
        const uint8_t* left = both.at(x, y);
        const uint8_t* middle = both.at(16 + gap + x, y);
        const uint8_t* difference = both.at(2 * (16 + gap) + x, y);
        for (int c = 0; c < 3; ++c) {
          REQUIRE(left[c] == a.at(x, y)[c]);
          REQUIRE(middle[c] == b.at(x, y)[c]);
          // Background in both renderings: nothing to differ.
          if (left[c] == 0 && middle[c] == 0) {
            REQUIRE(difference[c] == 0);
            ++background;
          }
        }
        lit += left[0] > 0;
      }
      for (int x = 16; x < 16 + gap; ++x) REQUIRE(both.at(x, y)[0] == 0);
    }
    CHECK(lit > 0);
    CHECK(background > 0);  // the difference panel's background was checked too
  }
  CHECK(render("--side-by-side --mode static --frame 0 --out '" + pattern + "'") == 2);
  CHECK(render("--side-by-side --frame 0,1 --out '" + (dir / "one.png").string() + "'") == 2);
}

TEST_CASE("strad render --continuous-time: frame by frame unchanged, space-time rendered",
          "[render]") {
  const test::TempDir dir, logs;
  const std::string scene = "'" + test::sceneFile("analytic/blocker-crossing.json") +
                            "' --width 16 --height 12 --eps 0.05 --threads 1 --frame 9 ";
  const auto render = [&](const std::string& arguments, const std::string& name) {
    const std::string out = (dir / name).string();
    REQUIRE(test::runStrad("render " + scene + arguments + " --out '" + out + "'", logs).exitCode ==
            0);
    return readPng(out);
  };
  // Each frame's hierarchy holds one frame: no neighbouring leaf in time to blend with.
  CHECK(render("--mode static --continuous-time", "a.png").rgb ==
        render("--mode static", "b.png").rgb);
  CHECK(render("--mode spacetime --continuous-time", "c.png").width == 16);
}
