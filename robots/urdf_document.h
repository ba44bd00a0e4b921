#pragma once
// Private to robots/: the URDF file read element by element with tinyxml2,
// each element with its line, and every fact urdfdom does not check (finite
// numbers, limits in order, one tree, meshes inside the search path) checked
// before urdfdom builds the model (DESIGN §6).

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "scenes/resource_path.h"

namespace eugene::robots::urdf_document {

struct GeometryElement {
  int line = 0;
  std::filesystem::path mesh;  // resolved, when the geometry is a <mesh>
};

struct LinkElement {
  std::string name;
  int line = 0;
  std::vector<GeometryElement> visuals;  // in file order, as urdfdom keeps them
  std::vector<GeometryElement> collisions;
};

struct JointElement {
  std::string name;
  std::string type;
  std::string parent, child;  // link names
  std::string mimic;          // the leader joint's name, empty when none
  int line = 0;
};

struct Document {
  int robot_line = 0;
  std::vector<LinkElement> links;    // file order
  std::vector<JointElement> joints;  // file order
  std::string root;                  // the one link without a parent
};

struct Limits {
  std::size_t max_links = 10'000;
  std::size_t max_joints = 10'000;
};

// The file's elements once every check holds; kBadInput "file:line: reason"
// for the first that does not. `text` is the whole file.
core::Result<Document> read(const std::string& text, const std::filesystem::path& file,
                            const scenes::ResourceRoots& roots, const Limits& limits);

}  // namespace eugene::robots::urdf_document
