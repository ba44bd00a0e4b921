#include "scenes/collision_world.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <set>
#include <utility>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/capsule_capsule.h>
#include <fcl/narrowphase/distance.h>

namespace eugene::scenes {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

// Discrete checks with FCL's own GJK: its libccd default is slower for the
// cylinder-against-mesh checks that dominate planning.
const fcl::CollisionRequestd& collision_request() {
  static const fcl::CollisionRequestd request(1, false, 1, false, true, fcl::GST_INDEP);
  return request;
}

const fcl::DistanceRequestd& distance_request() {
  static const fcl::DistanceRequestd request(false, false, 0.0, 0.0, 1e-6, fcl::GST_INDEP);
  return request;
}

Geometry make_mesh(const TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  if (model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size())) != fcl::BVH_OK ||
      model->addSubModel(points, triangles) != fcl::BVH_OK || model->endModel() != fcl::BVH_OK)
    return nullptr;
  return model;
}

struct GeometryMaker {
  Geometry operator()(const Box& s) const { return std::make_shared<fcl::Boxd>(2.0 * s.half_extents); }
  Geometry operator()(const Cylinder& s) const {
    return std::make_shared<fcl::Cylinderd>(s.radius, s.height);
  }
  Geometry operator()(const Sphere& s) const { return std::make_shared<fcl::Sphered>(s.radius); }
  Geometry operator()(const Capsule& s) const { return std::make_shared<fcl::Capsuled>(s.radius, s.length); }
  Geometry operator()(const TriangleMesh& s) const { return make_mesh(s); }
};

// Validated shape → FCL geometry; the error names `what` (a body or "probe").
core::Result<Geometry> make_geometry(const Shape& shape, const std::string& what) {
  if (auto reason = validate(shape)) return core::fail(core::ErrorCode::kBadInput, what + ": " + *reason);
  try {
    Geometry geometry = std::visit(GeometryMaker{}, shape);
    if (!geometry) return core::fail(core::ErrorCode::kBadInput, what + ": FCL refused the mesh");
    return geometry;
  } catch (const std::exception& e) {
    return core::fail(core::ErrorCode::kInternal, what + ": FCL failed: " + e.what());
  }
}

bool rigid_and_finite(const core::Transform& pose) {
  if (!pose.matrix().allFinite()) return false;
  const core::Mat3 r = pose.linear();
  return (r.transpose() * r - core::Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-6 && r.determinant() > 0.0;
}

// Environment objects carry their Body in the user data; the probe carries none.
const Body* body_of(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b) {
  if (a->getUserData() != nullptr) return static_cast<const Body*>(a->getUserData());
  return static_cast<const Body*>(b->getUserData());
}

struct CollideData {
  const Body* hit = nullptr;
};

bool collide_callback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto& state = *static_cast<CollideData*>(data);
  fcl::CollisionResultd result;
  fcl::collide(a, b, collision_request(), result);
  if (result.isCollision()) state.hit = body_of(a, b);
  return state.hit != nullptr;  // true stops the traversal
}

struct DistanceData {
  double best = std::numeric_limits<double>::infinity();
  const Body* nearest = nullptr;
  double stop_below = 0.0;  // once nearer than this, the answer is known
  // Bodies farther than this need not be looked at (clear_by's margin).
  double ignore_beyond = std::numeric_limits<double>::infinity();
};

bool distance_callback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& prune) {
  auto& state = *static_cast<DistanceData*>(data);
  // The gap between the world-frame boxes bounds the distance from below, so a
  // body no nearer than that bound needs no narrowphase.
  const double lower_bound = a->getAABB().distance(b->getAABB());
  if (lower_bound >= std::min(state.best, state.ignore_beyond)) {
    prune = std::min(state.best, state.ignore_beyond);
    return false;
  }
  fcl::DistanceResultd result;
  fcl::distance(a, b, distance_request(), result);
  const double d = std::max(0.0, result.min_distance);
  if (d < state.best) {
    state.best = d;
    state.nearest = body_of(a, b);
  }
  // The tree skips every subtree whose bounds are farther than `prune`.
  prune = std::min(state.best, state.ignore_beyond);
  return state.best < state.stop_below;
}

}  // namespace

// ---- Probe ----

struct Probe::Impl {
  explicit Impl(Geometry g) : geometry(std::move(g)), object(geometry) {}

  fcl::CollisionObjectd* at(const core::Transform& pose) {
    object.setTransform(pose);
    object.computeAABB();  // the broadphase culls with the world-frame box
    return &object;
  }

  Geometry geometry;
  fcl::CollisionObjectd object;
};

core::Result<Probe> Probe::make(const Shape& shape) {
  auto geometry = make_geometry(shape, "probe");
  if (!geometry) return std::unexpected(geometry.error());
  return Probe(std::make_unique<Impl>(std::move(*geometry)));
}

Probe::Probe(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Probe::Probe(Probe&&) noexcept = default;
Probe& Probe::operator=(Probe&&) noexcept = default;
Probe::~Probe() = default;

// ---- CollisionWorld ----

struct CollisionWorld::Impl {
  std::vector<Body> bodies;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;  // parallel to bodies
  fcl::DynamicAABBTreeCollisionManagerd manager;

  std::optional<std::string_view> collides(fcl::CollisionObjectd* probe) const {
    CollideData data;
    manager.collide(probe, &data, collide_callback);
    if (data.hit == nullptr) return std::nullopt;
    return std::string_view(data.hit->name);
  }

  // With a margin, the search stops at the first body nearer than it and skips
  // bodies farther than it, so the distance is exact only below the margin.
  Clearance distance(fcl::CollisionObjectd* probe, std::optional<double> margin) const {
    if (auto hit = collides(probe)) return Clearance{0.0, *hit};
    DistanceData data;
    if (margin) data.stop_below = data.ignore_beyond = *margin;
    manager.distance(probe, &data, distance_callback);
    Clearance clearance;
    clearance.distance = data.best;
    if (data.nearest != nullptr) clearance.nearest_body = data.nearest->name;
    return clearance;
  }
};

core::Result<CollisionWorld> CollisionWorld::build(std::vector<Body> environment) {
  auto impl = std::make_unique<Impl>();
  impl->bodies = std::move(environment);
  std::set<std::string> names;
  for (const Body& body : impl->bodies) {
    const std::string what = "body '" + body.name + "'";
    if (body.name.empty()) return core::fail(core::ErrorCode::kBadInput, "a body has no name");
    if (!names.insert(body.name).second)
      return core::fail(core::ErrorCode::kBadInput, what + " appears more than once");
    if (!rigid_and_finite(body.pose))
      return core::fail(core::ErrorCode::kBadInput, what + ": pose is not a finite rigid transform");
    auto geometry = make_geometry(body.shape, what);
    if (!geometry) return std::unexpected(geometry.error());
    auto object = std::make_unique<fcl::CollisionObjectd>(std::move(*geometry), body.pose);
    object->computeAABB();
    object->setUserData(const_cast<Body*>(&body));  // read only, through body_of()
    impl->objects.push_back(std::move(object));
  }
  // Bodies are not resized after this point, so the user-data pointers stay valid.
  std::vector<fcl::CollisionObjectd*> registered;
  for (auto& object : impl->objects) registered.push_back(object.get());
  impl->manager.registerObjects(registered);
  impl->manager.setup();
  return CollisionWorld(std::move(impl));
}

CollisionWorld::CollisionWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;
CollisionWorld::~CollisionWorld() = default;

std::optional<std::string_view> CollisionWorld::collides(Probe& probe, const core::Transform& pose) const {
  return impl_->collides(probe.impl_->at(pose));
}

Clearance CollisionWorld::distance(Probe& probe, const core::Transform& pose) const {
  return impl_->distance(probe.impl_->at(pose), std::nullopt);
}

bool CollisionWorld::clear_by(Probe& probe, const core::Transform& pose, double margin) const {
  return impl_->distance(probe.impl_->at(pose), margin).distance >= margin;
}

core::Result<std::optional<std::string_view>> CollisionWorld::collides(const Shape& shape,
                                                                       const core::Transform& pose) const {
  auto probe = Probe::make(shape);
  if (!probe) return std::unexpected(probe.error());
  return collides(*probe, pose);
}

core::Result<Clearance> CollisionWorld::distance(const Shape& shape, const core::Transform& pose) const {
  auto probe = Probe::make(shape);
  if (!probe) return std::unexpected(probe.error());
  return distance(*probe, pose);
}

core::Result<bool> CollisionWorld::clear_by(const Shape& shape, const core::Transform& pose,
                                            double margin) const {
  auto probe = Probe::make(shape);
  if (!probe) return std::unexpected(probe.error());
  return clear_by(*probe, pose, margin);
}

std::size_t CollisionWorld::size() const { return impl_->bodies.size(); }
const Body& CollisionWorld::body(std::size_t index) const { return impl_->bodies[index]; }

// ---- pairs ----

bool collide(Probe& a, const core::Transform& pose_a, Probe& b, const core::Transform& pose_b) {
  fcl::CollisionResultd result;
  fcl::collide(a.impl_->at(pose_a), b.impl_->at(pose_b), collision_request(), result);
  return result.isCollision();
}

double distance(Probe& a, const core::Transform& pose_a, Probe& b, const core::Transform& pose_b) {
  if (collide(a, pose_a, b, pose_b)) return 0.0;
  fcl::DistanceResultd result;
  fcl::distance(&a.impl_->object, &b.impl_->object, distance_request(), result);  // placed by collide()
  return std::max(0.0, result.min_distance);
}

double segment_distance(const core::Vec3& a0, const core::Vec3& a1, const core::Vec3& b0,
                        const core::Vec3& b1) {
  double s = 0.0, t = 0.0;
  fcl::Vector3d on_a, on_b;
  return std::sqrt(fcl::detail::closestPtSegmentSegment<double>(a0, a1, b0, b1, &s, &t, &on_a, &on_b));
}

}  // namespace eugene::scenes
