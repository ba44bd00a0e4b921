#include "robots/urdf_loader.h"

#include <limits>
#include <map>
#include <mutex>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "core/files.h"
#include "robots/urdf_document.h"

namespace eugene::robots {

namespace fs = std::filesystem;
using core::Result;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// urdfdom reports through console_bridge, which prints to the terminal by
// default; its first error becomes the refusal's reason instead. The handler
// is process-wide, hence the lock.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& text, std::string& error) {
  static std::mutex console_lock;
  const std::lock_guard lock(console_lock);
  CapturedLog captured;
  console_bridge::useOutputHandler(&captured);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    captured.first_error = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  error = captured.first_error.empty() ? "urdfdom could not build the model" : captured.first_error;
  return model;
}

core::Transform to_transform(const urdf::Pose& pose) {
  core::Transform transform = core::Transform::Identity();
  transform.translation() = core::Vec3(pose.position.x, pose.position.y, pose.position.z);
  transform.linear() = core::Quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                           .normalized()
                           .toRotationMatrix();
  return transform;
}

Geometry to_geometry(const urdf::Geometry& shape, const urdf::Pose& origin,
                     const urdf_document::GeometryElement& element) {
  Geometry geometry;
  geometry.origin = to_transform(origin);
  geometry.line = element.line;
  switch (shape.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(shape);
      geometry.kind = Geometry::Kind::kBox;
      geometry.size = core::Vec3(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(shape);
      geometry.kind = Geometry::Kind::kCylinder;
      geometry.radius = cylinder.radius;
      geometry.length = cylinder.length;
      break;
    }
    case urdf::Geometry::SPHERE:
      geometry.kind = Geometry::Kind::kSphere;
      geometry.radius = static_cast<const urdf::Sphere&>(shape).radius;
      break;
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(shape);
      geometry.kind = Geometry::Kind::kMesh;
      geometry.mesh = element.mesh;
      geometry.scale = core::Vec3(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      break;
    }
  }
  return geometry;
}

Result<Link> to_link(const urdf::Link& source, const urdf_document::LinkElement& element,
                     const fs::path& file) {
  Link link;
  link.name = source.name;
  link.line = element.line;
  if (source.inertial) {
    const urdf::Inertial& in = *source.inertial;
    Inertial inertial;
    inertial.mass = in.mass;
    inertial.frame = to_transform(in.origin);
    inertial.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    link.inertial = inertial;
  }
  if (source.visual_array.size() != element.visuals.size() ||
      source.collision_array.size() != element.collisions.size())
    return core::bad_input(file.string(), element.line,
                           "link '" + link.name + "': a <visual> or <collision> urdfdom did not read");
  for (std::size_t i = 0; i < source.visual_array.size(); ++i) {
    const urdf::Visual& visual = *source.visual_array[i];
    Geometry geometry = to_geometry(*visual.geometry, visual.origin, element.visuals[i]);
    if (visual.material) {
      const urdf::Color& c = visual.material->color;
      geometry.rgba = std::array<double, 4>{c.r, c.g, c.b, c.a};
    }
    link.visuals.push_back(geometry);
  }
  for (std::size_t i = 0; i < source.collision_array.size(); ++i) {
    const urdf::Collision& collision = *source.collision_array[i];
    link.collisions.push_back(to_geometry(*collision.geometry, collision.origin, element.collisions[i]));
  }
  return link;
}

JointType to_type(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    default:
      return JointType::kFixed;
  }
}

Joint to_joint(const urdf::Joint& source, const urdf_document::JointElement& element,
               const std::map<std::string, int>& link_index) {
  Joint joint;
  joint.name = source.name;
  joint.line = element.line;
  joint.type = to_type(source.type);
  joint.parent_link = link_index.at(source.parent_link_name);
  joint.child_link = link_index.at(source.child_link_name);
  joint.origin = to_transform(source.parent_to_joint_origin_transform);
  joint.axis = core::Vec3(source.axis.x, source.axis.y, source.axis.z).normalized();
  JointLimits& limits = joint.limits;
  limits.velocity = limits.effort = kInfinity;
  if (source.limits) {
    if (source.limits->velocity > 0.0) limits.velocity = source.limits->velocity;
    if (source.limits->effort > 0.0) limits.effort = source.limits->effort;
    limits.lower = source.limits->lower;
    limits.upper = source.limits->upper;
  }
  if (joint.type == JointType::kContinuous || joint.type == JointType::kFixed) {
    limits.lower = joint.type == JointType::kFixed ? 0.0 : -kInfinity;
    limits.upper = joint.type == JointType::kFixed ? 0.0 : kInfinity;
  }
  return joint;
}

}  // namespace

Result<RobotModel> load_urdf(const fs::path& file, const UrdfLoadOptions& options) {
  auto text = core::read_file(file, options.max_file_bytes);
  if (!text) return std::unexpected(text.error());
  return parse_urdf(*text, file, options);
}

Result<RobotModel> parse_urdf(const std::string& text, const fs::path& file, const UrdfLoadOptions& options) {
  // A bare file name lies in the working folder.
  scenes::ResourceRoots roots{file.has_parent_path() ? file.parent_path() : fs::path("."), "URDF file",
                              options.search_path, true};
  auto document = urdf_document::read(text, file, roots, {});
  if (!document) return std::unexpected(document.error());
  std::string urdfdom_error;
  const urdf::ModelInterfaceSharedPtr source = parse_with_urdfdom(text, urdfdom_error);
  if (!source) return core::bad_input(file.string(), document->robot_line, "urdfdom: " + urdfdom_error);

  RobotModel model;
  model.name = source->getName();
  model.file = file;
  std::map<std::string, int> link_index;
  for (const urdf_document::LinkElement& element : document->links) {
    const urdf::LinkConstSharedPtr link = source->getLink(element.name);
    if (!link)
      return core::bad_input(file.string(), element.line, "urdfdom did not read link '" + element.name + "'");
    auto converted = to_link(*link, element, file);
    if (!converted) return std::unexpected(converted.error());
    link_index[element.name] = static_cast<int>(model.links.size());
    model.links.push_back(std::move(*converted));
  }
  model.root_link = link_index.at(document->root);

  // Depth first from the root, children in file order: parents come before
  // their children, and the configuration follows the chains.
  std::map<std::string, std::vector<const urdf_document::JointElement*>> below;
  for (const urdf_document::JointElement& element : document->joints)
    below[element.parent].push_back(&element);
  std::vector<const urdf_document::JointElement*> stack;
  for (auto it = below[document->root].rbegin(); it != below[document->root].rend(); ++it)
    stack.push_back(*it);
  while (!stack.empty()) {
    const urdf_document::JointElement& element = *stack.back();
    stack.pop_back();
    const urdf::JointConstSharedPtr joint = source->getJoint(element.name);
    if (!joint)
      return core::bad_input(file.string(), element.line,
                             "urdfdom did not read joint '" + element.name + "'");
    const int index = static_cast<int>(model.joints.size());
    model.joints.push_back(to_joint(*joint, element, link_index));
    model.links[static_cast<std::size_t>(model.joints.back().parent_link)].child_joints.push_back(index);
    model.links[static_cast<std::size_t>(model.joints.back().child_link)].parent_joint = index;
    const auto& children = below[element.child];
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  // The leader by the name the element checks read (and found to exist).
  std::map<std::string, const urdf_document::JointElement*> element_of;
  for (const urdf_document::JointElement& element : document->joints) element_of[element.name] = &element;
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    Joint& joint = model.joints[j];
    const urdf::JointConstSharedPtr source_joint = source->getJoint(joint.name);
    const urdf_document::JointElement& element = *element_of.at(joint.name);
    if (!element.mimic.empty()) {
      const int leader = model.joint_index(element.mimic);
      if (leader < 0 || !source_joint->mimic)
        return core::bad_input(file.string(), element.line,
                               "urdfdom did not read the mimic of joint '" + joint.name + "'");
      joint.mimic = Mimic{leader, source_joint->mimic->multiplier, source_joint->mimic->offset};
    } else if (joint.type != JointType::kFixed) {
      joint.dof = model.dof_count();
      model.dof_joints.push_back(static_cast<int>(j));
    }
  }
  return model;
}

}  // namespace eugene::robots
