# The host, in eight libraries by job, and the codi program:
#   codi_ranks    mpi/: the processes a command runs on (MPI ranks, or the one process)
#   codi_io       io/: the controller's input and output of spec section 8 and an episode's robot
#   codi_params   ga/evolve_options, ga/run_setup: a run's parameters and what they decide
#                 without an engine (seeds, trials, worlds)
#   codi_episode  episode/: episodes run in batches on an engine, one lane per robot
#   codi_ga       ga/: the GA, its checkpoints and sweeps
#   codi_args     cli/cli, cli/options: command lines, option tables, the exit path
#   codi_regress  regress/: engines run side by side on cases (codi regress)
#   codi_cli      cli/: the codi subcommands
# The SystemC program (platform/) uses codi_io, codi_params and codi_args, none of which links an
# engine.
add_library(codi_ranks STATIC mpi/ranks.cc)
target_link_libraries(codi_ranks PUBLIC codi_common)
if(MPI_CXX_FOUND)
  target_link_libraries(codi_ranks PRIVATE MPI::MPI_CXX)
  target_compile_definitions(codi_ranks PRIVATE CODI_WITH_MPI)
endif()
codi_set_warnings(codi_ranks)

add_library(codi_io STATIC io/controller_io.cc io/episode_robot.cc io/replay_trace.cc)
target_link_libraries(codi_io PUBLIC codi_format codi_robot)
codi_set_warnings(codi_io)

add_library(codi_params STATIC ga/evolve_options.cc ga/run_setup.cc)
target_link_libraries(codi_params PUBLIC codi_io)
target_compile_definitions(codi_params PRIVATE
  CODI_DEFAULT_WORLD="${PROJECT_SOURCE_DIR}/worlds/default.world")
codi_set_warnings(codi_params)

add_library(codi_episode STATIC episode/episode.cc episode/episodes.cc
  episode/rank_episodes.cc)
target_link_libraries(codi_episode PUBLIC codi_io codi_engine_factory codi_ranks)
codi_set_warnings(codi_episode)

add_library(codi_ga STATIC ga/checkpoint.cc ga/evolution.cc ga/sweep.cc)
target_link_libraries(codi_ga PUBLIC codi_params codi_episode)
codi_set_warnings(codi_ga)

add_library(codi_args STATIC cli/cli.cc cli/options.cc)
target_link_libraries(codi_args PUBLIC codi_params codi_ranks)
codi_set_warnings(codi_args)

add_library(codi_cli STATIC
  cli/analyze_command.cc
  cli/commands.cc
  cli/engines.cc
  cli/evaluate_command.cc
  cli/evolve_command.cc
  cli/network_roles.cc
  cli/random_genome_command.cc
  cli/regress_command.cc
  cli/render_command.cc
  cli/replay_command.cc
  cli/robot_commands.cc
  cli/run_command.cc
  cli/sweep_command.cc
  cli/world_command.cc)
target_link_libraries(codi_cli PUBLIC codi_args codi_ga codi_analysis codi_regress)
codi_set_warnings(codi_cli)

add_executable(codi cli/main.cc)
target_link_libraries(codi PRIVATE codi_cli)
codi_set_warnings(codi)

# codi regress: engines run side by side on drawn cases, their first divergence explained and
# shrunk.
add_library(codi_regress STATIC regress/icarus.cc regress/regress.cc regress/regress_case.cc)
target_link_libraries(codi_regress PUBLIC codi_format codi_engine_factory codi_rule)
codi_set_warnings(codi_regress)
# The RTL under Icarus Verilog (and the netlists the test fixtures build) as engines of codi
# regress, when Icarus is installed.
find_program(CODI_IVERILOG_BIN iverilog)
find_program(CODI_VVP_BIN vvp)
if(CODI_IVERILOG_BIN AND CODI_VVP_BIN)
  target_compile_definitions(codi_regress PRIVATE
    CODI_IVERILOG="${CODI_IVERILOG_BIN}" CODI_VVP_PATH="${CODI_VVP_BIN}"
    CODI_RTL_DIR="${CODI_RTL_DIR}" CODI_GATES_DIR="${PROJECT_BINARY_DIR}/tests/gates")
endif()
