#include "exporters/gltf_builder.h"
#include "robots/forward_kinematics.h"

namespace eugene::exporters::gltf_builder {

std::string check_robot(const ExportRobot& robot, const std::function<void(const std::string&)>& name) {
  name(robot.name);
  if (robot.model == nullptr) return "robot '" + robot.name + "' has no model";
  for (const robots::Link& link : robot.model->links) name(robot.name + ":" + link.name);
  for (const robots::LinkShape& visual : robot.visuals) {
    name(robot.name + ":" + visual.body.name);
    if (visual.link < 0 || visual.link >= static_cast<int>(robot.model->links.size()))
      return "robot '" + robot.name + "' has a visual of another model";
    if (const auto reason = scenes::validate(visual.body.shape))
      return "visual '" + visual.body.name + "': " + *reason;
  }
  if (robot.root_track.empty() || robot.configurations.size() != robot.root_track.size())
    return "robot '" + robot.name + "' has no frames, or not one configuration a frame";
  for (std::size_t f = 0; f < robot.root_track.size(); ++f) {
    if (robot.configurations[f].size() != robot.model->dof_count())
      return "robot '" + robot.name + "' has configurations of another model";
    if (!robot.root_track[f].matrix().allFinite() || !robot.configurations[f].allFinite())
      return "robot '" + robot.name + "' has a non-finite pose";
  }
  return {};
}

aiNode* robot_node(SceneBuilder& b, const ExportRobot& robot) {
  const robots::RobotModel& model = *robot.model;
  const std::size_t frames = robot.root_track.size();
  std::vector<std::vector<Transform>> local(model.links.size());
  local[static_cast<std::size_t>(model.root_link)] = robot.root_track;
  for (std::size_t f = 0; f < frames; ++f) {
    const Eigen::VectorXd positions = model.joint_positions(robot.configurations[f]);
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      const robots::Joint& joint = model.joints[j];
      local[static_cast<std::size_t>(joint.child_link)].push_back(
          robots::joint_transform(joint, positions[static_cast<Eigen::Index>(j)]));
    }
  }
  std::vector<aiNode*> links;
  std::vector<std::vector<aiNode*>> children(model.links.size());
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const std::string name = robot.name + ":" + model.links[l].name;
    links.push_back(make_node(name, matrix(local[l].front())));
    const int parent_joint = model.links[l].parent_joint;
    // A fixed joint's link keeps its node transform; the rest move.
    if (parent_joint < 0 ||
        model.joints[static_cast<std::size_t>(parent_joint)].type != robots::JointType::kFixed)
      b.channel(name, local[l]);
  }
  for (const robots::LinkShape& visual : robot.visuals) {
    const std::string name = robot.name + ":" + visual.body.name;
    const auto rgba = visual.rgba.value_or(std::array<double, 4>{0.62, 0.62, 0.64, 1.0});
    const unsigned material = b.material(
        name, {static_cast<float>(rgba[0]), static_cast<float>(rgba[1]), static_cast<float>(rgba[2])});
    aiNode* node = make_node(name, matrix(visual.body.pose));
    attach_mesh(node, b.mesh(name, tessellate(visual.body.shape), material));
    children[static_cast<std::size_t>(visual.link)].push_back(node);
  }
  for (const robots::Joint& joint : model.joints)
    children[static_cast<std::size_t>(joint.parent_link)].push_back(
        links[static_cast<std::size_t>(joint.child_link)]);
  for (std::size_t l = 0; l < model.links.size(); ++l) adopt(links[l], children[l]);
  aiNode* group = make_node(robot.name);
  adopt(group, {links[static_cast<std::size_t>(model.root_link)]});
  return group;
}

}  // namespace eugene::exporters::gltf_builder
