// URDF text of any shape: the element checks and urdfdom refuse it or build
// the robot, never a crash. Mesh paths resolve beside a folder that does not
// exist, so no real file is read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "robots/urdf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)eugene::robots::parse_urdf(std::string(reinterpret_cast<const char*>(data), size),
                                   "/nonexistent/eugene-fuzz/robot.urdf");
  return 0;
}
