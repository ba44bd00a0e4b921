#include "planning/roadmap_file.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>

#include "core/files.h"
#include "core/hash.h"

namespace eugene::planning {
namespace {

constexpr char kMagic[8] = {'E', 'U', 'G', 'R', 'M', 'A', 'P', '\0'};
constexpr std::size_t kMaxFileBytes = std::size_t{512} << 20;

using core::fnv1a;

class Writer {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void text(std::string_view s) {
    u64(s.size());
    bytes_.append(s);
  }
  void raw(std::string_view s) { bytes_.append(s); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  bool ok() const { return ok_; }
  std::size_t left() const { return bytes_.size() - at_; }
  std::uint8_t u8() {
    if (at_ >= bytes_.size()) {
      ok_ = false;
      return 0;
    }
    return static_cast<std::uint8_t>(bytes_[at_++]);
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t{u8()} << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t{u8()} << (8 * i);
    return v;
  }
  double f64() { return std::bit_cast<double>(u64()); }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

void put_transform(Writer& w, const core::Transform& t) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) w.f64(t.matrix()(r, c));
  }
}

void put_shape(Writer& w, const scenes::Shape& shape) {
  w.u8(static_cast<std::uint8_t>(shape.index()));
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, scenes::Box>) {
          for (int i = 0; i < 3; ++i) w.f64(s.half_extents[i]);
        } else if constexpr (std::is_same_v<T, scenes::Cylinder>) {
          w.f64(s.radius), w.f64(s.height);
        } else if constexpr (std::is_same_v<T, scenes::Sphere>) {
          w.f64(s.radius);
        } else if constexpr (std::is_same_v<T, scenes::Capsule>) {
          w.f64(s.radius), w.f64(s.length);
        } else {
          w.u64(s.vertices.size());
          for (const core::Vec3& v : s.vertices) w.f64(v.x()), w.f64(v.y()), w.f64(v.z());
          w.u64(s.triangles.size());
          for (const auto& t : s.triangles) w.u32(t[0]), w.u32(t[1]), w.u32(t[2]);
        }
      },
      shape);
}

void put_shell(Writer& w, const HandShell& s) {
  for (int i = 0; i < 3; ++i) w.f64(s.shoulder[i]);
  for (double v : {s.r_min, s.r_max, s.z_min, s.z_max, s.min_forward}) w.f64(v);
}

LoadedRoadmap corrupt(const std::string& why) {
  return {std::nullopt, "rebuilt: corrupt file (" + why + ")"};
}

}  // namespace

std::uint64_t roadmap_key(const ReducedModel& model, const LearnSettings& settings) {
  Writer w;
  const scenes::Scene& scene = model.scene();
  w.u64(scene.environment.size());
  for (const scenes::Body& body : scene.environment) {
    w.text(body.name);
    put_shape(w, body.shape);
    put_transform(w, body.pose);
  }
  w.u64(scene.actors.size());
  for (const scenes::Actor& actor : scene.actors) w.f64(actor.radius), w.f64(actor.height);
  w.u64(scene.object.parts.size());
  for (const scenes::Body& part : scene.object.parts) {
    put_shape(w, part.shape);
    put_transform(w, part.pose);
  }
  w.u8(scene.object.keep_horizontal ? 1 : 0);
  w.u64(scene.object.grasps.size());
  for (const scenes::Grasp& grasp : scene.object.grasps) {
    w.u32(static_cast<std::uint32_t>(grasp.actor));
    w.u8(grasp.hand == scenes::Hand::kLeft ? 0 : 1);
    put_transform(w, grasp.frame);
  }
  for (const ReachModel& reach : model.reach()) put_shell(w, reach.left), put_shell(w, reach.right);
  w.f64(model.settings().collision_margin), w.f64(model.settings().max_tilt),
      w.f64(model.settings().max_hold_turn), w.f64(model.settings().max_hold_shift),
      w.f64(model.settings().max_hold_drop);
  w.u32(static_cast<std::uint32_t>(settings.stop_after)),
      w.u32(static_cast<std::uint32_t>(settings.max_nodes));
  w.u32(static_cast<std::uint32_t>(settings.links_per_component));
  w.u32(static_cast<std::uint32_t>(settings.query_links_per_component));
  w.f64(settings.cycle_ratio);
  w.u32(static_cast<std::uint32_t>(settings.other_neighbours));
  w.f64(settings.between_fraction);
  w.f64(settings.sampler.bridge_fraction);
  w.f64(settings.path.max_end_angle);
  w.f64(settings.sampler.heading_spread), w.u32(static_cast<std::uint32_t>(settings.sampler.attempts));
  const PathSettings& p = settings.path;
  for (double v : {p.kappa_max, p.bending_weight, p.resolution, p.object_weight, p.max_edge_length}) w.f64(v);
  w.u32(static_cast<std::uint32_t>(p.object_carriers.size()));
  for (int c : p.object_carriers) w.u32(static_cast<std::uint32_t>(c));
  // Only a kind that does not walk changes the key: walkers' files stay valid.
  for (std::size_t a = 0; a < p.steering.size(); ++a)
    if (p.steering[a] != Steering::kForwardBezier)
      w.u32(static_cast<std::uint32_t>(a)), w.u8(static_cast<std::uint8_t>(p.steering[a]));
  return fnv1a(w.bytes());
}

core::Result<void> check_roadmap_target(const std::filesystem::path& file) {
  if (auto usable = core::check_output_file(file); !usable) return usable;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec) || std::filesystem::file_size(file, ec) == 0) return {};
  std::ifstream in(file, std::ios::binary);
  char head[sizeof kMagic] = {};
  in.read(head, sizeof head);
  if (!in || std::memcmp(head, kMagic, sizeof kMagic) != 0) {
    return core::fail(core::ErrorCode::kCannotWrite,
                      "is not a roadmap file of Eugene's (no EUGRMAP header): refusing to overwrite it",
                      file.string());
  }
  return {};
}

core::Result<void> save_roadmap(const std::filesystem::path& file, const Roadmap& roadmap,
                                std::uint64_t key) {
  if (auto usable = check_roadmap_target(file); !usable) return usable;
  Writer w;
  w.raw(std::string_view(kMagic, sizeof kMagic));
  w.u32(kRoadmapFormatVersion);
  w.u64(key);
  const auto& nodes = roadmap.nodes();
  const std::uint32_t actors = nodes.empty() ? 0 : static_cast<std::uint32_t>(nodes.front().q.actors.size());
  w.u32(actors), w.u32(static_cast<std::uint32_t>(nodes.size())),
      w.u32(static_cast<std::uint32_t>(roadmap.edges().size()));
  for (const Node& node : nodes) {
    w.u8(static_cast<std::uint8_t>(node.kind));
    for (const Pose2& p : node.q.actors) w.f64(p.x), w.f64(p.y), w.f64(p.theta);
    for (int i = 0; i < 3; ++i) w.f64(node.q.object_position[i]);
    const core::Quat& r = node.q.object_rotation;
    w.f64(r.w()), w.f64(r.x()), w.f64(r.y()), w.f64(r.z());
  }
  for (const Edge& edge : roadmap.edges()) {
    w.u32(static_cast<std::uint32_t>(edge.from)), w.u32(static_cast<std::uint32_t>(edge.to)),
        w.f64(edge.cost);
  }
  w.u64(fnv1a(w.bytes()));
  return core::write_file_atomic(file, w.bytes());
}

LoadedRoadmap load_roadmap(const std::filesystem::path& file, std::uint64_t key, int actor_count) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return {std::nullopt, "rebuilt: no roadmap file"};
  auto bytes = core::read_file(file, kMaxFileBytes);
  if (!bytes) return {std::nullopt, "rebuilt: unreadable file (" + bytes.error().what() + ")"};
  return parse_roadmap(*bytes, key, actor_count);
}

LoadedRoadmap parse_roadmap(std::string_view data, std::uint64_t key, int actor_count) {
  if (data.size() < sizeof kMagic + 4 + 8 + 12 + 8) return corrupt("too short");
  if (std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) return corrupt("not a roadmap file");
  Reader tail(data.substr(data.size() - 8));
  if (tail.u64() != fnv1a(data.substr(0, data.size() - 8))) return corrupt("checksum mismatch");

  Reader r(data.substr(sizeof kMagic, data.size() - sizeof kMagic - 8));
  const std::uint32_t version = r.u32();
  if (version != kRoadmapFormatVersion) {
    return {std::nullopt, "rebuilt: format version " + std::to_string(version)};
  }
  if (r.u64() != key) return {std::nullopt, "rebuilt: scene changed"};
  const std::uint32_t actors = r.u32(), node_count = r.u32(), edge_count = r.u32();
  if (node_count > 0 && actors != static_cast<std::uint32_t>(actor_count)) return corrupt("actor count");
  const std::size_t node_bytes = 1 + 8 * (3 * std::size_t{actors} + 7);
  if (r.left() != node_count * node_bytes + edge_count * std::size_t{16}) return corrupt("size");

  Roadmap roadmap;
  for (std::uint32_t n = 0; n < node_count; ++n) {
    const std::uint8_t kind = r.u8();
    if (kind > static_cast<std::uint8_t>(NodeKind::kCycle)) return corrupt("node kind");
    Configuration q;
    for (std::uint32_t a = 0; a < actors; ++a) {
      Pose2 p;
      p.x = r.f64(), p.y = r.f64(), p.theta = r.f64();
      q.actors.push_back(p);
    }
    for (int i = 0; i < 3; ++i) q.object_position[i] = r.f64();
    const double w = r.f64(), x = r.f64(), y = r.f64(), z = r.f64();
    q.object_rotation = core::Quat(w, x, y, z);
    bool finite = q.object_position.allFinite() && q.object_rotation.coeffs().allFinite();
    for (const Pose2& p : q.actors)
      finite = finite && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
    if (!finite || std::abs(q.object_rotation.norm() - 1.0) > 1e-9) return corrupt("configuration values");
    roadmap.add_node(std::move(q), static_cast<NodeKind>(kind));
  }
  for (std::uint32_t e = 0; e < edge_count; ++e) {
    const std::uint32_t from = r.u32(), to = r.u32();
    const double cost = r.f64();
    if (from >= node_count || to >= node_count || !std::isfinite(cost) || cost < 0)
      return corrupt("edge values");
    if (!roadmap.add_edge(static_cast<int>(from), static_cast<int>(to), cost))
      return corrupt("repeated edge");
  }
  if (!r.ok()) return corrupt("truncated");
  return {std::move(roadmap), ""};
}

}  // namespace eugene::planning
