add_library(codi_host STATIC
  cli.cc
  controller.cc
  evolution.cc
  evolve_command.cc
  file_util.cc
  random_genome.cc
  random_genome_command.cc
  robot_commands.cc
  run_command.cc)
target_link_libraries(codi_host PUBLIC codi_sim codi_robot)
target_compile_definitions(codi_host PRIVATE
  CODI_DEFAULT_WORLD="${PROJECT_SOURCE_DIR}/worlds/default.world")
codi_set_warnings(codi_host)

add_executable(codi main.cc)
target_link_libraries(codi PRIVATE codi_host)
codi_set_warnings(codi)
