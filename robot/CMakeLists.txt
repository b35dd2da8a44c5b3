# The Khepera arena: the robot, its sensors, world files and pictures. It does not depend on
# the CA engines.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(codi_robot STATIC khepera.cc svg.cc world.cc)
target_include_directories(codi_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(codi_robot PUBLIC Eigen3::Eigen)
codi_set_warnings(codi_robot)
