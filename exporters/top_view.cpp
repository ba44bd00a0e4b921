#include "exporters/top_view.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/files.h"

namespace eugene::exporters {
namespace {

using core::Vec2;
using core::Vec3;

// A body's outline seen from above [m, world floor] and its top [m].
struct Footprint {
  std::vector<std::vector<Vec2>> polygons;  // convex, or a mesh's triangles
  double top = 0.0;
};

std::vector<Vec2> ring(const core::Transform& pose, const Vec3& centre, double radius, double z_half) {
  std::vector<Vec2> points;
  constexpr int kSides = 24;
  for (double z : {-z_half, z_half}) {
    for (int i = 0; i < kSides; ++i) {
      const double a = 2 * core::kPi * i / kSides;
      const Vec3 p = pose * (centre + Vec3(radius * std::cos(a), radius * std::sin(a), z));
      points.emplace_back(p.x(), p.y());
    }
  }
  return points;
}

std::vector<Vec2> convex_hull(const std::vector<Vec2>& points) {
  // OpenCV's hull takes single precision: ample for a picture.
  std::vector<cv::Point2f> in, out;
  for (const Vec2& p : points) in.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  cv::convexHull(in, out);
  std::vector<Vec2> hull;
  for (const cv::Point2f& p : out) hull.emplace_back(p.x, p.y);
  return hull;
}

Footprint footprint(const scenes::Shape& body_shape, const core::Transform& pose) {
  Footprint f;
  std::vector<Vec3> corners;  // for the top height
  std::vector<Vec2> outline;
  std::visit(
      [&](const auto& shape) {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, scenes::Box>) {
          for (int i = 0; i < 8; ++i) {
            const Vec3 c(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
            const Vec3 p = pose * c.cwiseProduct(shape.half_extents);
            corners.push_back(p);
            outline.emplace_back(p.x(), p.y());
          }
        } else if constexpr (std::is_same_v<T, scenes::Cylinder>) {
          outline = ring(pose, Vec3::Zero(), shape.radius, 0.5 * shape.height);
          f.top = (pose * Vec3(0, 0, 0.5 * shape.height)).z();
          f.top = std::max(f.top, (pose * Vec3(0, 0, -0.5 * shape.height)).z()) +
                  shape.radius * std::hypot(pose.linear()(2, 0), pose.linear()(2, 1));
        } else if constexpr (std::is_same_v<T, scenes::Sphere>) {
          outline = ring(pose, Vec3::Zero(), shape.radius, 0.0);
          f.top = pose.translation().z() + shape.radius;
        } else if constexpr (std::is_same_v<T, scenes::Capsule>) {
          for (double end : {-0.5 * shape.length, 0.5 * shape.length}) {
            const auto r = ring(pose, Vec3(0, 0, end), shape.radius, 0.0);
            outline.insert(outline.end(), r.begin(), r.end());
            f.top = std::max(f.top, (pose * Vec3(0, 0, end)).z() + shape.radius);
          }
        } else {
          for (const auto& t : shape.triangles) {
            std::vector<Vec2> tri;
            for (auto i : t) {
              const Vec3 p = pose * shape.vertices[i];
              tri.emplace_back(p.x(), p.y());
              f.top = std::max(f.top, p.z());
            }
            f.polygons.push_back(std::move(tri));
          }
        }
      },
      body_shape);
  for (const Vec3& c : corners) f.top = std::max(f.top, c.z());
  if (!outline.empty()) f.polygons.push_back(convex_hull(outline));
  return f;
}

class Canvas {
 public:
  Canvas(const Vec2& lo, const Vec2& hi, int width) : lo_(lo) {
    scale_ = (width - 2 * kMargin) / std::max(hi.x() - lo.x(), 1e-3);
    const int height = static_cast<int>(std::ceil((hi.y() - lo.y()) * scale_)) + 2 * kMargin + kTitle;
    image = cv::Mat(height, width, CV_8UC3, cv::Scalar(250, 250, 250));
    hi_y_ = hi.y();
  }
  cv::Point px(const Vec2& p) const {  // world +Y is up in the picture
    return {static_cast<int>(std::lround(kMargin + (p.x() - lo_.x()) * scale_)),
            static_cast<int>(std::lround(kMargin + kTitle + (hi_y_ - p.y()) * scale_))};
  }
  int length(double metres) const { return std::max(1, static_cast<int>(std::lround(metres * scale_))); }
  void polygon(const std::vector<Vec2>& points, const cv::Scalar& colour, bool fill) {
    std::vector<cv::Point> pts;
    for (const Vec2& p : points) pts.push_back(px(p));
    if (fill)
      cv::fillConvexPoly(image, pts, colour, cv::LINE_AA);
    else
      cv::polylines(image, pts, true, colour, 1, cv::LINE_AA);
  }
  cv::Mat image;
  static constexpr int kMargin = 30, kTitle = 26;

 private:
  Vec2 lo_;
  double scale_ = 1.0, hi_y_ = 0.0;
};

// Distinct, print-friendly colours per actor (BGR).
const cv::Scalar kActorColours[] = {{192, 101, 21}, {40, 40, 200}, {50, 150, 40}, {160, 60, 160}};

}  // namespace

core::Result<std::string> render_top_view(const scenes::Scene& scene, const TopViewContent& content,
                                          const TopViewSettings& settings) {
  if (settings.width < 320 || settings.width > 8000)
    return core::fail(core::ErrorCode::kBadInput, "top view: width must be 320..8000 px");
  std::vector<Footprint> prints;
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  auto grow = [&](const Vec2& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
  for (const scenes::Body& body : scene.environment) {
    prints.push_back(footprint(body.shape, body.pose));
    for (const auto& poly : prints.back().polygons)
      for (const Vec2& p : poly) grow(p);
  }
  for (const scenes::Actor& actor : scene.actors) {
    for (const auto& pose : {actor.start, actor.goal}) {
      grow(Vec2(pose.x, pose.y) - Vec2::Constant(actor.radius));
      grow(Vec2(pose.x, pose.y) + Vec2::Constant(actor.radius));
    }
  }
  for (const TopViewPath& path : content.actors)
    for (const Vec2& p : path.points)
      if (!p.allFinite()) return core::fail(core::ErrorCode::kBadInput, "top view: non-finite path point");
  if (!(lo.x() <= hi.x())) lo = Vec2(-1, -1), hi = Vec2(1, 1);

  try {
    Canvas canvas(lo, hi, settings.width);
    // Low things first, so a tall body is never hidden under a low one.
    std::vector<std::size_t> order(prints.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](auto a, auto b) { return prints[a].top < prints[b].top; });
    for (std::size_t i : order) {
      const double shade = 225.0 - 140.0 * std::clamp(prints[i].top / 2.5, 0.0, 1.0);
      for (const auto& poly : prints[i].polygons) {
        canvas.polygon(poly, cv::Scalar(shade, shade, shade), true);
        if (poly.size() > 3) canvas.polygon(poly, cv::Scalar(70, 70, 70), false);
      }
    }
    for (const auto& [a, b] : content.roadmap_edges) {
      cv::line(canvas.image, canvas.px(a), canvas.px(b), cv::Scalar(200, 185, 160), 1, cv::LINE_AA);
    }
    const int every = std::max(1, settings.cylinder_every);
    for (std::size_t n = 0; n < content.object_poses.size(); n += every) {
      for (const scenes::Body& part : scene.object.parts) {
        for (const auto& poly : footprint(part.shape, content.object_poses[n] * part.pose).polygons)
          canvas.polygon(poly, cv::Scalar(30, 140, 230), false);
      }
    }
    for (std::size_t a = 0; a < content.actors.size(); ++a) {
      const TopViewPath& path = content.actors[a];
      const cv::Scalar colour = kActorColours[a % std::size(kActorColours)];
      for (std::size_t n = 0; n < path.points.size(); n += every) {
        cv::circle(canvas.image, canvas.px(path.points[n]), canvas.length(path.radius), colour, 1,
                   cv::LINE_AA);
        if (n < path.headings.size()) {
          const Vec2 tip =
              path.points[n] + path.radius * Vec2(std::cos(path.headings[n]), std::sin(path.headings[n]));
          cv::line(canvas.image, canvas.px(path.points[n]), canvas.px(tip), colour, 1, cv::LINE_AA);
        }
      }
      for (std::size_t n = 1; n < path.points.size(); ++n) {
        cv::line(canvas.image, canvas.px(path.points[n - 1]), canvas.px(path.points[n]), colour, 2,
                 cv::LINE_AA);
      }
    }
    for (std::size_t a = 0; a < scene.actors.size(); ++a) {
      const cv::Scalar colour = kActorColours[a % std::size(kActorColours)];
      const scenes::Actor& actor = scene.actors[a];
      cv::circle(canvas.image, canvas.px({actor.start.x, actor.start.y}), 5, colour, cv::FILLED, cv::LINE_AA);
      cv::drawMarker(canvas.image, canvas.px({actor.goal.x, actor.goal.y}), colour, cv::MARKER_CROSS, 14, 2);
    }
    const std::string title = settings.title.empty() ? scene.name : settings.title;
    cv::putText(canvas.image, title, {Canvas::kMargin, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6,
                cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", canvas.image, png, {cv::IMWRITE_PNG_COMPRESSION, 6}))
      return core::fail(core::ErrorCode::kInternal, "top view: PNG encoding failed");
    return std::string(png.begin(), png.end());
  } catch (const std::exception& e) {
    return core::fail(core::ErrorCode::kInternal, std::string("top view: OpenCV failed: ") + e.what());
  }
}

core::Result<void> save_top_view(const std::filesystem::path& path, const scenes::Scene& scene,
                                 const TopViewContent& content, const TopViewSettings& settings) {
  auto png = render_top_view(scene, content, settings);
  if (!png) return std::unexpected(png.error());
  return core::write_file_atomic(path, *png);
}

}  // namespace eugene::exporters
