# urdfdom and tinyxml2 stay behind the module's .cpp files (DESIGN §2).
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(console_bridge REQUIRED)
eugene_module(robots PUBLIC eugene_core eugene_kinematics eugene_scenes PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2
              console_bridge::console_bridge)
