#include "core/sim/camera_renderer.h"

#include <algorithm>
#include <cmath>

#include "core/sim/procedural_noise.h"
#include "core/sim/texture.h"

namespace cicerone::sim {
namespace {

constexpr double kTilePixelsPerMetre = 64.0;
constexpr int kTileSize = 128;  // 2 m of material, repeated
constexpr double kFarthest = 60.0;
constexpr double kFloorTile = 0.5;  // m, the floor's checkerboard of tiles
constexpr std::uint8_t kFloorLight[3] = {150, 112, 74};
constexpr std::uint8_t kFloorDark[3] = {128, 94, 60};

inline void putScaled(std::uint8_t* p, const std::uint8_t* c, int k) {
  p[0] = std::uint8_t(std::min(255, (c[0] * k) >> 8));
  p[1] = std::uint8_t(std::min(255, (c[1] * k) >> 8));
  p[2] = std::uint8_t(std::min(255, (c[2] * k) >> 8));
}

inline void putRgb(std::uint8_t* p, unsigned c) {
  p[0] = std::uint8_t(c >> 16);
  p[1] = std::uint8_t(c >> 8);
  p[2] = std::uint8_t(c);
}

}  // namespace

struct CameraRenderer::Prism {
  Solid::Shape shape = Solid::Shape::Circle;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< circle centre / bounding centre
  double radius = 0.0;                               ///< circle radius / bounding radius
  std::vector<Eigen::Vector2d> vertices;
  std::vector<Eigen::Vector2d> normals;  ///< outward, per edge
  double z0 = 0.0, z1 = 1.0;
  const sensors::RgbImage* tile = nullptr;
  unsigned top_colour = 0;
};

struct CameraRenderer::Span {
  const Prism* prism;
  double t_in, t_out;
  Eigen::Vector2d normal;
  double u;  ///< position on the surface, for the material tile
};

CameraRenderer::CameraRenderer(const World& world, const StaticScene& scene,
                               const CameraModel& model)
    : world_(world), scene_(scene), model_(model) {
  wall_textures_.resize(scene_.wallSegments().size());
  for (const Solid& s : scene_.solids()) static_prisms_.push_back(prepare(s));
}

CameraRenderer::~CameraRenderer() = default;

geometry::Pose3 CameraRenderer::baseToCamera() const {
  geometry::Pose3 T = geometry::Pose3::Identity();
  const double c = std::cos(model_.yaw), s = std::sin(model_.yaw);
  Eigen::Matrix3d R;
  // Columns: camera x (right), y (down), z (forward) in base coordinates.
  R.col(2) = Eigen::Vector3d(c, s, 0.0);
  R.col(0) = Eigen::Vector3d(s, -c, 0.0);
  R.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
  T.linear() = R;
  T.translation() = Eigen::Vector3d(0.0, 0.0, model_.height);
  return T;
}

const sensors::RgbImage& CameraRenderer::wallTexture(int i) {
  if (!wall_textures_[size_t(i)]) {
    const WallSegment& ws = scene_.wallSegments()[size_t(i)];
    wall_textures_[size_t(i)] = std::make_unique<sensors::RgbImage>(renderWallSegmentTexture(
        world_, world_.walls[size_t(ws.wall)], ws.segment, kTexturePixelsPerMetre));
  }
  return *wall_textures_[size_t(i)];
}

const sensors::RgbImage& CameraRenderer::materialTile(const std::string& material) {
  auto it = tiles_.find(material);
  if (it != tiles_.end()) return it->second;
  sensors::RgbImage tile(kTileSize, kTileSize);
  for (int y = 0; y < kTileSize; ++y) {
    for (int x = 0; x < kTileSize; ++x) {
      putRgb(tile.row(y) + 3 * x, sampleMaterial(material, (x + 0.5) / kTilePixelsPerMetre,
                                                 (kTileSize - y - 0.5) / kTilePixelsPerMetre));
    }
  }
  return tiles_.emplace(material, std::move(tile)).first->second;
}

void CameraRenderer::drawWallColumn(sensors::RgbImage& image, int x, int y0, int y1,
                                    const sensors::RgbImage& tex, double u, double wall_height,
                                    double t, double rows_per_height, int shade) const {
  const sensors::CameraIntrinsics& K = model_.intrinsics;
  // Texture row as a linear function of the image row, in 16.16 fixed point.
  const double texel_per_row = t / rows_per_height * kTexturePixelsPerMetre;
  const double fy0 =
      (wall_height - model_.height) * kTexturePixelsPerMetre - 0.5 + (y0 - K.cy) * texel_per_row;
  std::int64_t fy = std::llround(fy0 * 65536.0);
  const std::int64_t step = std::llround(texel_per_row * 65536.0);
  const std::int64_t fy_max = std::int64_t(std::max(0, tex.height - 2)) << 16;
  const double fx = std::clamp(u * kTexturePixelsPerMetre - 0.5, 0.0, double(tex.width - 1));
  const int tx = std::min(int(fx), std::max(0, tex.width - 2));
  const int wx = int((fx - tx) * 256.0);
  const int dx = tex.width > 1 ? 3 : 0;
  const int dy = tex.height > 1 ? 3 * tex.width : 0;
  if (texel_per_row >= 1.0) {
    // Minified: nearest texel is enough.
    for (int y = y0; y < y1; ++y, fy += step) {
      const std::int64_t q = std::clamp<std::int64_t>(fy + 32768, 0, fy_max + 65535);
      putScaled(image.row(y) + 3 * x, tex.row(int(q >> 16)) + 3 * (tx + (wx >= 128 ? 1 : 0)),
                shade);
    }
    return;
  }
  // Magnified, near the wall: bilinear, so that paintings do not show their texels.
  for (int y = y0; y < y1; ++y, fy += step) {
    const std::int64_t q = std::clamp<std::int64_t>(fy, 0, fy_max + 65535);
    const int ty = int(std::min(q, fy_max) >> 16);
    const int wy = int((q - (std::int64_t(ty) << 16)) >> 8);
    const std::uint8_t* r0 = tex.row(ty) + 3 * tx;
    const std::uint8_t* r1 = r0 + dy;
    std::uint8_t c[3];
    for (int ch = 0; ch < 3; ++ch) {
      const int top = r0[ch] * (256 - wx) + r0[ch + dx] * wx;
      const int bottom = r1[ch] * (256 - wx) + r1[ch + dx] * wx;
      c[ch] = std::uint8_t((top * (256 - std::min(wy, 256)) + bottom * std::min(wy, 256)) >> 16);
    }
    putScaled(image.row(y) + 3 * x, c, shade);
  }
}

CameraRenderer::Prism CameraRenderer::prepare(const Solid& s) {
  Prism p;
  p.shape = s.shape;
  p.z0 = s.z_min;
  p.z1 = s.z_max;
  p.tile = &materialTile(s.material);
  p.top_colour = scaleRgb(sampleMaterial(s.material, 0.3, 0.3), 1.1);
  if (s.shape == Solid::Shape::Circle) {
    p.center = s.center;
    p.radius = s.radius;
    return p;
  }
  p.vertices = s.polygon;
  double area = 0.0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < s.polygon.size(); ++i) {
    const Eigen::Vector2d& a = s.polygon[i];
    const Eigen::Vector2d& b = s.polygon[(i + 1) % s.polygon.size()];
    area += a.x() * b.y() - b.x() * a.y();
    c += a;
  }
  c /= double(std::max<size_t>(1, s.polygon.size()));
  const double sign = area >= 0.0 ? 1.0 : -1.0;  // outward normals for either orientation
  for (size_t i = 0; i < s.polygon.size(); ++i) {
    const Eigen::Vector2d e = s.polygon[(i + 1) % s.polygon.size()] - s.polygon[i];
    p.normals.push_back(sign * Eigen::Vector2d(e.y(), -e.x()).normalized());
    p.radius = std::max(p.radius, (s.polygon[i] - c).norm());
  }
  p.center = c;
  return p;
}

std::shared_ptr<const sensors::RgbImage> CameraRenderer::render(const geometry::Pose2& T_map_base,
                                                                const std::vector<Solid>& extra) {
  const sensors::CameraIntrinsics& K = model_.intrinsics;
  auto image = std::make_shared<sensors::RgbImage>(K.width, K.height);
  const double hc = model_.height;
  const double phi = T_map_base.theta() + model_.yaw;
  const Eigen::Vector2d fwd(std::cos(phi), std::sin(phi)), right(std::sin(phi), -std::cos(phi));
  const Eigen::Vector2d o = T_map_base.translation();
  double ceiling = 0.0;
  for (const Wall& w : world_.walls) ceiling = std::max(ceiling, w.height);

  // Solids that can be in view: in front of the camera (bounding circle) and not too far.
  std::vector<Prism> dynamic;
  dynamic.reserve(extra.size());
  for (const Solid& s : extra) dynamic.push_back(prepare(s));
  std::vector<const Prism*> candidates;
  for (const auto* list : {&static_prisms_, &dynamic}) {
    for (const Prism& p : *list) {
      const Eigen::Vector2d rel = p.center - o;
      if (rel.dot(fwd) > -p.radius && rel.norm() < kFarthest) candidates.push_back(&p);
    }
  }

  std::vector<unsigned> ceiling_rows(size_t(K.height));
  for (int y = 0; y < K.height; ++y) {
    const double k = std::clamp(0.75 + 0.25 * y / K.cy, 0.6, 1.0);
    ceiling_rows[size_t(y)] = packRgb(214 * k, 210 * k, 200 * k);
  }
  std::vector<Span> spans;
  for (int x = 0; x < K.width; ++x) {
    const double xc = (x - K.cx) / K.fx;
    Eigen::Vector2d ray = fwd + xc * right;
    const double L = ray.norm();
    const Eigen::Vector2d d = ray / L;
    const double rows_per_height = K.fy * L;  // y = cy + (hc - z) * rows_per_height / t

    const RayHit wall = scene_.castRay(o, d, kFarthest, 0.0, false);
    const double t_wall = wall.kind == RayHit::Kind::Wall ? wall.t : kFarthest;

    // Background: ceiling, wall, floor.
    int wall_top = 0, wall_bottom = K.height;
    const sensors::RgbImage* tex = nullptr;
    double wall_height = ceiling;
    if (wall.kind == RayHit::Kind::Wall) {
      wall_height = scene_.wallSegments()[size_t(wall.index)].height;
      wall_top = int(std::ceil(K.cy + (hc - wall_height) * rows_per_height / t_wall));
      wall_bottom = int(std::floor(K.cy + hc * rows_per_height / t_wall)) + 1;
      tex = &wallTexture(wall.index);
    }
    const int shade_wall = int(256.0 * (0.72 + 0.28 * std::abs(wall.normal.dot(d))) *
                               std::clamp(1.1 - 0.02 * t_wall, 0.6, 1.0));
    const int ceiling_end = std::clamp(wall_top, 0, K.height);
    const int wall_end = tex ? std::clamp(wall_bottom, ceiling_end, K.height) : ceiling_end;
    for (int y = 0; y < ceiling_end; ++y) {
      putRgb(image->row(y) + 3 * x, ceiling_rows[size_t(y)]);
    }
    if (tex)
      drawWallColumn(*image, x, ceiling_end, wall_end, *tex, wall.u, wall_height, t_wall,
                     rows_per_height, shade_wall);
    for (int y = wall_end; y < K.height; ++y) {
      std::uint8_t* px = image->row(y) + 3 * x;
      if (y <= K.cy) {
        putRgb(px, 0x202020);
        continue;
      }
      // Floor tiles: where this pixel's ray meets the floor.
      const double tf = hc * rows_per_height / (y - K.cy);
      const Eigen::Vector2d q = o + d * tf;
      const bool odd =
          (int(std::floor(q.x() / kFloorTile)) + int(std::floor(q.y() / kFloorTile))) & 1;
      const int k = int(256.0 * std::clamp(1.05 - 0.04 * tf, 0.55, 1.0));
      putScaled(px, odd ? kFloorLight : kFloorDark, k);
    }

    // Solids in front of the wall, drawn back to front.
    spans.clear();
    for (const Prism* p : candidates) {
      double t_in, t_out;
      Eigen::Vector2d n;
      double u;
      if (p->shape == Solid::Shape::Circle) {
        const Eigen::Vector2d m = o - p->center;
        const double b = m.dot(d);
        const double disc = b * b - (m.squaredNorm() - p->radius * p->radius);
        if (disc <= 0.0) continue;
        const double sq = std::sqrt(disc);
        t_in = -b - sq;
        t_out = -b + sq;
        const Eigen::Vector2d q = o + d * t_in - p->center;
        n = q / p->radius;
        u = std::atan2(q.y(), q.x()) * p->radius;
      } else {
        t_in = 0.0;
        t_out = kFarthest;
        n = -d;
        bool miss = false;
        for (size_t i = 0; i < p->vertices.size(); ++i) {
          const double num = p->normals[i].dot(p->vertices[i] - o);
          const double den = p->normals[i].dot(d);
          if (std::abs(den) < 1e-12) {
            if (num < 0.0) miss = true;
            continue;
          }
          const double t = num / den;
          if (den < 0.0) {
            if (t > t_in) {
              t_in = t;
              n = p->normals[i];
            }
          } else {
            t_out = std::min(t_out, t);
          }
        }
        if (miss || t_in >= t_out) continue;
        const Eigen::Vector2d q = o + d * t_in;
        u = q.x() + q.y();
      }
      if (t_in <= 0.05 || t_in >= t_wall) continue;  // behind, inside, or hidden by the wall
      spans.push_back({p, t_in, std::min(t_out, t_wall), n, u});
    }
    std::sort(spans.begin(), spans.end(),
              [](const Span& a, const Span& b) { return a.t_in > b.t_in; });
    for (const Span& s : spans) {
      const Prism& p = *s.prism;
      auto row = [&](double z, double t) { return K.cy + (hc - z) * rows_per_height / t; };
      const int shade = int(256.0 * (0.55 + 0.45 * std::max(0.0, s.normal.dot(-d))) *
                            std::clamp(1.1 - 0.02 * s.t_in, 0.6, 1.0));
      // Front face.
      const int y0 = std::max(0, int(std::ceil(row(p.z1, s.t_in))));
      const int y1 = std::min(K.height - 1, int(std::floor(row(p.z0, s.t_in))));
      const int tx =
          ((int(std::floor(s.u * kTilePixelsPerMetre)) % kTileSize) + kTileSize) % kTileSize;
      for (int y = y0; y <= y1; ++y) {
        const double z = hc - (y - K.cy) * s.t_in / rows_per_height;
        const int ty =
            ((kTileSize - 1 - int(z * kTilePixelsPerMetre)) % kTileSize + kTileSize) % kTileSize;
        putScaled(image->row(y) + 3 * x, p.tile->row(ty) + 3 * tx, shade);
      }
      // Top face seen from above, bottom face seen from below.
      double ya = -1, yb = -1;
      unsigned cap = p.top_colour;
      if (hc > p.z1) {
        ya = row(p.z1, s.t_out);
        yb = row(p.z1, s.t_in);
      } else if (hc < p.z0) {
        ya = row(p.z0, s.t_in);
        yb = row(p.z0, s.t_out);
        cap = scaleRgb(p.top_colour, 0.5);
      }
      if (yb > ya) {
        const int c0 = std::max(0, int(std::ceil(ya))),
                  c1 = std::min(K.height - 1, int(std::floor(yb)));
        for (int y = c0; y <= c1; ++y) putRgb(image->row(y) + 3 * x, cap);
      }
    }
  }
  return image;
}

}  // namespace cicerone::sim
