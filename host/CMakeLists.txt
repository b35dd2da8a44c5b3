# codi_host: the controller loop of spec section 8 and the GA; codi_cli: the codi subcommands;
# codi: the program.
add_library(codi_host STATIC
  checkpoint.cc
  controller.cc
  evolution.cc
  evolve_options.cc
  network_roles.cc
  sweep.cc)
target_link_libraries(codi_host PUBLIC codi_engine_factory codi_robot codi_analysis)
target_compile_definitions(codi_host PRIVATE
  CODI_DEFAULT_WORLD="${PROJECT_SOURCE_DIR}/worlds/default.world")
codi_set_warnings(codi_host)

add_library(codi_cli STATIC
  analyze_command.cc
  cli.cc
  commands.cc
  evolve_command.cc
  replay_command.cc
  evaluate_command.cc
  replay_trace.cc
  random_genome_command.cc
  render_command.cc
  robot_commands.cc
  world_command.cc
  sweep_command.cc
  run_command.cc)
target_link_libraries(codi_cli PUBLIC codi_host codi_analysis)
codi_set_warnings(codi_cli)

add_executable(codi main.cc)
target_link_libraries(codi PRIVATE codi_cli)
codi_set_warnings(codi)
