#include "solver/analysis/path_traced_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/accel/ray_caster.h"
#include "solver/util/parallel.h"
#include "solver/util/sampling.h"

namespace strad {

namespace {

// A bounce leaves from this far above its surface, relative to the scene's diagonal: some 170
// times the error of a hit point in single precision, so that no ray meets the face it leaves
// (a planar face cannot be met again in front of itself), and small enough that no light leaks
// through a contact.
constexpr double kBounceOffset = 1e-5;

// splitmix64: a stream of uniform doubles in [0, 1), the same for the same seed.
class RandomStream {
 public:
  explicit RandomStream(uint64_t seed) : state_(seed) {}
  double uniform() {
    state_ += 0x9E3779B97F4A7C15ull;
    return double(mixBits(state_) >> 11) * 0x1p-53;
  }
  Vec2 uniform2() {
    const double u = uniform();
    return Vec2(u, uniform());
  }

 private:
  uint64_t state_;
};

// The world point of a face's parameter point (bilinear on quads, barycentric on triangles).
Vec3 pointAt(const Polygon& p, const Vec2& uv) {
  const auto& v = p.vertices;
  if (p.count == 4) return bilinear(v, uv);
  return v[0] + uv.x * (v[1] - v[0]) + uv.y * (v[2] - v[0]);
}

// The area that pointOnPolygon(p, s) stands for per unit of s: the inverse of its density over
// the polygon. The bilinear map's Jacobian on quads; the area on triangles, which
// pointOnPolygon samples uniformly.
double areaPerSample(const Polygon& p, const Vec2& s) {
  const auto& v = p.vertices;
  if (p.count != 4) return p.area();
  const Vec3 du = (1 - s.y) * (v[1] - v[0]) + s.y * (v[2] - v[3]);
  const Vec3 dv = (1 - s.x) * (v[3] - v[0]) + s.x * (v[2] - v[1]);
  return glm::length(glm::cross(du, dv));
}

// A direction about unit normal n with density cos(theta) / pi.
Vec3 cosineDirection(const Vec3& n, const Vec2& s) {
  const Vec3 a = std::abs(n.x) > 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  const Vec3 t = glm::normalize(glm::cross(a, n)), b = glm::cross(n, t);
  const double r = std::sqrt(s.x), phi = 2 * std::numbers::pi * s.y;
  return r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0, 1 - s.x)) * n;
}

// What one frame's paths share: the faces placed at the frame and the ray caster.
struct FrameScene {
  const Scene& scene;
  const Visibility& visibility;
  int frame;
  std::vector<Polygon> polygons;
  std::vector<Vec3> normals;
  RayCaster caster;
  double offset;

  FrameScene(const Visibility& v, int k)
      : scene(v.placement().scene()), visibility(v), frame(k), caster(v.placement(), k) {
    const Placement& placement = v.placement();
    for (uint32_t f = 0; f < scene.faces.size(); ++f) {
      polygons.push_back(placement.facePolygon(f, k));
      normals.push_back(polygons.back().normal());
    }
    offset = kBounceOffset * glm::length(placement.bounds().hi - placement.bounds().lo);
  }
};

}  // namespace

GridPathTracer::GridPathTracer(const Visibility& visibility, const EvaluationGrid& grid)
    : visibility_(&visibility), grid_(&grid) {
  const Scene& scene = visibility.placement().scene();
  double total = 0;
  for (uint32_t f = 0; f < scene.faces.size(); ++f) {
    const Material& m = scene.materialOf(f);
    if (!m.emits()) continue;
    // Rigid motion keeps every face's area: the power is the same at every frame.
    const double power = (m.emission.x + m.emission.y + m.emission.z) *
                         visibility.placement().facePolygon(f, 0).area();
    if (!(power > 0)) continue;
    total += power;
    emitters_.push_back(f);
    emitterCdf_.push_back(total);
  }
  for (double& c : emitterCdf_) c /= total;
}

namespace {

// The direct light at x (on a face with normal n) from one point drawn on an emitting face, over
// the probability of drawing it: E cos cos / (pi r^2) V per unit area.
Vec3 directLight(const FrameScene& at, const std::vector<uint32_t>& emitters,
                 const std::vector<double>& cdf, const Vec3& x, const Vec3& n,
                 RandomStream& random) {
  if (emitters.empty()) return Vec3(0.0);
  const double pick = random.uniform();
  const size_t i = std::min<size_t>(std::upper_bound(cdf.begin(), cdf.end(), pick) - cdf.begin(),
                                    emitters.size() - 1);
  const double probability = cdf[i] - (i ? cdf[i - 1] : 0.0);
  const uint32_t e = emitters[i];
  const Vec2 s = random.uniform2();
  const Vec3 y = pointOnPolygon(at.polygons[e], s);
  const Vec3 d = y - x;
  const double r2 = glm::dot(d, d);
  if (!(r2 > 0)) return Vec3(0.0);
  const double r = std::sqrt(r2);
  const double cosX = glm::dot(n, d) / r, cosY = -glm::dot(at.normals[e], d) / r;
  if (cosX <= 0 || cosY <= 0) return Vec3(0.0);
  if (at.visibility.occluded(Segment{x, y}, at.frame)) return Vec3(0.0);
  const double kernel = cosX * cosY / (std::numbers::pi * r2);
  return at.scene.materialOf(e).emission *
         (kernel * areaPerSample(at.polygons[e], s) / probability);
}

// One path's estimate of H at x on face f: the direct light at each vertex, weighted by the
// reflectances met so far.
Vec3 irradianceSample(const FrameScene& at, const std::vector<uint32_t>& emitters,
                      const std::vector<double>& cdf, Vec3 x, uint32_t f, RandomStream& random) {
  Vec3 sum(0.0), throughput(1.0);
  for (;;) {
    const Vec3& n = at.normals[f];
    sum += throughput * directLight(at, emitters, cdf, x, n, random);
    const Vec3 direction = cosineDirection(n, random.uniform2());
    const auto hit = at.caster.intersect(Ray{x + at.offset * n, direction});
    if (!hit || !hit->frontFacing) return sum;
    const Vec3 reflectance = at.scene.materialOf(hit->face).reflectance;
    // Reflectances are below 1, so every path ends.
    const double survival = maxComponent(reflectance);
    if (!(random.uniform() < survival)) return sum;
    throughput *= reflectance / survival;
    x = x + at.offset * n + hit->distance * direction;
    f = hit->face;
  }
}

}  // namespace

PathTracedFrame GridPathTracer::trace(int frame, const PathTracingSettings& settings) const {
  const FrameScene at(*visibility_, frame);
  const std::vector<GridPoint>& points = grid_->points();
  PathTracedFrame out;
  out.radiosity.resize(points.size());
  out.standardError.resize(points.size());
  const double n = settings.pathsPerPoint;
  parallelFor(
      points.size(),
      [&](size_t i) {
        const GridPoint& p = points[i];
        const Material& m = at.scene.materialOf(p.face);
        const Vec3 x = pointAt(at.polygons[p.face], p.uv);
        // The same stream at every frame (common random numbers): where nothing near a point
        // moved, its paths repeat, so the estimate's change from frame to frame is the scene's
        // and not noise, and flicker against the reference measures the solution's.
        RandomStream random(hashCombine(settings.seed, i));
        // Welford's running mean and sum of squared deviations, per channel.
        Vec3 mean(0.0), squares(0.0);
        for (int path = 1; path <= settings.pathsPerPoint; ++path) {
          const Vec3 b = m.emission + m.reflectance * irradianceSample(at, emitters_, emitterCdf_,
                                                                       x, p.face, random);
          const Vec3 delta = b - mean;
          mean += delta / double(path);
          squares += delta * (b - mean);
        }
        out.radiosity[i] = Rgb(mean);
        out.standardError[i] = n > 1 ? Rgb(glm::sqrt(squares / (n - 1) / n)) : Rgb(0.0f);
      },
      4);
  return out;
}

}  // namespace strad
