# codi_robot: the Khepera arena: the robot, its sensors, world files and pictures. It depends
# on codi_common only, not on the CA engines.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(codi_robot STATIC khepera.cc plot.cc random_world.cc svg.cc world.cc)
target_link_libraries(codi_robot PUBLIC codi_common Eigen3::Eigen)
codi_set_warnings(codi_robot)
