#include "robots/link_shapes.h"

#include <map>
#include <string>
#include <utility>

#include "scenes/mesh_import.h"

namespace eugene::robots {

core::Result<std::vector<LinkShape>> link_shapes(const RobotModel& model, GeometrySet set) {
  std::vector<LinkShape> shapes;
  std::map<std::string, scenes::TriangleMesh> imported;  // by file
  const char* kind = set == GeometrySet::kVisual ? "visual" : "collision";
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const Link& link = model.links[l];
    const std::vector<Geometry>& geometries = set == GeometrySet::kVisual ? link.visuals : link.collisions;
    for (std::size_t g = 0; g < geometries.size(); ++g) {
      const Geometry& geometry = geometries[g];
      LinkShape shape;
      shape.link = static_cast<int>(l);
      shape.body.name = link.name + ":" + kind + std::to_string(g);
      shape.body.pose = geometry.origin;
      shape.rgba = geometry.rgba;
      switch (geometry.kind) {
        case Geometry::Kind::kBox:
          shape.body.shape = scenes::Box{geometry.size / 2.0};
          break;
        case Geometry::Kind::kCylinder:
          shape.body.shape = scenes::Cylinder{geometry.radius, geometry.length};
          break;
        case Geometry::Kind::kSphere:
          shape.body.shape = scenes::Sphere{geometry.radius};
          break;
        case Geometry::Kind::kMesh: {
          auto found = imported.find(geometry.mesh.string());
          if (found == imported.end()) {
            // COLLADA declares its unit and up axis (assimp applies both);
            // STL, OBJ and PLY in a URDF are metres in the link frame.
            auto mesh = scenes::import_mesh(geometry.mesh, {});
            if (!mesh) {
              core::Error error = mesh.error();
              error.message = "link '" + link.name + "': " + error.what();
              error.file = model.file.string();
              error.line = geometry.line;
              return std::unexpected(error);
            }
            found = imported.emplace(geometry.mesh.string(), std::move(*mesh)).first;
          }
          scenes::TriangleMesh mesh = found->second;
          for (core::Vec3& vertex : mesh.vertices) vertex = vertex.cwiseProduct(geometry.scale);
          // A mirroring scale turns the triangles inside out: wind them back.
          if (geometry.scale.prod() < 0.0) {
            for (auto& triangle : mesh.triangles) std::swap(triangle[1], triangle[2]);
          }
          shape.body.shape = std::move(mesh);
          break;
        }
      }
      shapes.push_back(std::move(shape));
    }
  }
  return shapes;
}

}  // namespace eugene::robots
