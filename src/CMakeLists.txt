# Compiled code off the hot path, each a target of its own, so the core stays header-only.

# CSV in and out (file:line:column errors, atomic output); JSON files under limits.
find_package(nlohmann_json 3 REQUIRED)
add_library(washout_io STATIC io/csv.cpp io/json_file.cpp)
# Position-independent, so that the Python module (a shared object) can link them.
set_target_properties(washout_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(washout_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(washout_io PUBLIC nlohmann_json::nlohmann_json)
target_compile_features(washout_io PUBLIC cxx_std_17)
washout_add_warnings(washout_io)

# Machine descriptions in files (JSON through nlohmann/json, header-only from Debian).
add_library(washout_machine_file STATIC machine/machine_file.cpp machine/machine_keys.cpp)
set_target_properties(washout_machine_file PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(washout_machine_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/machine)
target_link_libraries(washout_machine_file PUBLIC washout::washout PRIVATE washout_io nlohmann_json::nlohmann_json)
washout_add_warnings(washout_machine_file)

# The application layer (src/app): what every front end assembles, the same way: the
# parameter table, preset files, the motion system and its one builder, one parallel-for.
find_package(Threads REQUIRED)
add_library(washout_app STATIC app/parameter_table.cpp app/preset_file.cpp app/motion_system.cpp
  app/referees.cpp)
set_target_properties(washout_app PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(washout_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_link_libraries(washout_app PUBLIC washout::washout Threads::Threads
                      PRIVATE washout_io washout_machine_file nlohmann_json::nlohmann_json)
washout_add_warnings(washout_app)

# The application layer as the package installs it, washout::app: what a C++ host links to
# take its motion system as every front end does (app/motion_system.hpp: a preset by name or
# file, a machine by name or file, the one builder).  One archive of the layer's objects, the
# machine-file reader's and the JSON reader's (nlohmann/json is header-only and private to
# them), so that it needs nothing beyond the core's Eigen and the threads library; its headers
# installed under include/washout/app.
add_library(washout_app_package STATIC $<TARGET_OBJECTS:washout_app>
            $<TARGET_OBJECTS:washout_machine_file> $<TARGET_OBJECTS:washout_io>)
add_library(washout::app ALIAS washout_app_package)
set_target_properties(washout_app_package PROPERTIES OUTPUT_NAME washout-app EXPORT_NAME app)
target_include_directories(washout_app_package PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/app>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/machine>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/washout/app>)
target_link_libraries(washout_app_package PUBLIC washout Threads::Threads)
install(TARGETS washout_app_package EXPORT washoutTargets)
install(FILES app/motion_system.hpp app/parameter_table.hpp app/preset_file.hpp app/referees.hpp
              machine/machine_file.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/washout/app)

# The rest are the tools (the aircraft, replays, the live bridge, the judges, the CLI): not
# built for a host that takes the core and the application layer only.
if(NOT (WASHOUT_BUILD_TOOLS OR WASHOUT_BUILD_TESTS OR WASHOUT_BUILD_EXAMPLES
        OR WASHOUT_BUILD_BENCHMARKS OR WASHOUT_BUILD_FUZZERS OR WASHOUT_BUILD_C_API))
  return()
endif()

# The reference aircraft of Report Section 3.1 and the autopilot that flies its tasks.
add_library(washout_aircraft STATIC aircraft/aircraft.cpp aircraft/tasks.cpp)
target_include_directories(washout_aircraft PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/aircraft)
target_link_libraries(washout_aircraft PUBLIC washout::washout)
target_compile_features(washout_aircraft PUBLIC cxx_std_17)
washout_add_warnings(washout_aircraft)

find_package(CLI11 REQUIRED)
add_executable(washout-trajectories aircraft/trajectories_main.cpp)
target_link_libraries(washout-trajectories PRIVATE washout_aircraft CLI11::CLI11)
washout_add_warnings(washout-trajectories)

# `cmake --build --preset release --target trajectories` regenerates data/*.csv and the
# figures of docs/aircraft.md (Debian's matplotlib, for /usr/bin/python3).
add_custom_target(trajectories
  COMMAND washout-trajectories --out ${PROJECT_SOURCE_DIR}/data
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/plot_trajectories.py
          ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/docs/figures
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Flying the three tasks and plotting them"
  VERBATIM)

# Replays of trajectories through the stepper, their summaries and the eps fit.
add_library(washout_replay STATIC replay/frames.cpp replay/session.cpp replay/summary.cpp)
set_target_properties(washout_replay PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(washout_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/replay)
target_link_libraries(washout_replay PUBLIC washout::washout washout_io washout_machine_file
                      washout_app PRIVATE nlohmann_json::nlohmann_json)
washout_add_warnings(washout_replay)

# The live bridge: UDP in from a host, UDP out to the platform; the formats controllers read
# and their wires, UDP and serial ports (live/platform_output.hpp).  The sockets and serial
# ports are standalone Asio's on every system (Debian's libasio-dev, header-only: run.cpp,
# platform_sink.cpp); on Linux, serial rates outside Asio's B-constants (Motion4Sim's 250000)
# through termios2 on the port's handle (serial_termios2.cpp).
if(WASHOUT_BUILD_LIVE)
  find_path(WASHOUT_ASIO_INCLUDE_DIR asio.hpp REQUIRED DOC "standalone Asio (Debian's libasio-dev)")
  add_library(washout_live STATIC live/formats.cpp live/live.cpp live/platform_output.cpp
              live/host_formats.cpp live/hosts/jsbsim.cpp live/hosts/flightgear.cpp
              live/hosts/xplane.cpp live/hosts/dcs.cpp live/hosts/msfs.cpp live/run.cpp live/platform_sink.cpp)
  if(NOT WIN32)
    target_sources(washout_live PRIVATE live/serial_termios2.cpp)
  endif()
  target_include_directories(washout_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/live)
  target_link_libraries(washout_live PUBLIC washout_replay)
  target_include_directories(washout_live SYSTEM PRIVATE ${WASHOUT_ASIO_INCLUDE_DIR})
  target_compile_definitions(washout_live PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)
  if(WIN32)
    target_compile_definitions(washout_live PRIVATE _WIN32_WINNT=0x0A00)
    target_link_libraries(washout_live PRIVATE ws2_32 mswsock)
  endif()
  washout_add_warnings(washout_live)
endif()

# The tools that judge a washout (src/judges), over the application layer.
# The OMCT-style frequency response of the whole motion system.
add_library(washout_omct STATIC judges/omct.cpp)
target_include_directories(washout_omct PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/judges)
target_link_libraries(washout_omct PUBLIC washout_replay)
washout_add_warnings(washout_omct)

if(WASHOUT_BUILD_JUDGES)
  # Tuning against the referee: NLopt's derivative-free BOBYQA (Debian's libnlopt-cxx-dev,
  # whose nlopt.hpp wraps the C library).
  find_package(NLopt CONFIG REQUIRED)
  add_library(washout_tune STATIC judges/tune.cpp)
  target_include_directories(washout_tune PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/judges)
  if(TARGET NLopt::nlopt_cxx)
    target_link_libraries(washout_tune PUBLIC washout_replay PRIVATE NLopt::nlopt_cxx)
  else()
    target_link_libraries(washout_tune PUBLIC washout_replay PRIVATE NLopt::nlopt)
  endif()
  washout_add_warnings(washout_tune)

  # The offline optimum: NLopt's L-BFGS on the referee with an exact gradient; the judge:
  # every washout and the optimum on a flight; its report: the tables of every flight.
  add_library(washout_optimum STATIC judges/optimum.cpp judges/optimum_objective.cpp judges/judge.cpp
              judges/judge_report.cpp)
  target_include_directories(washout_optimum PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/judges)
  if(TARGET NLopt::nlopt_cxx)
    target_link_libraries(washout_optimum PUBLIC washout_replay washout_tune washout_omct
                          PRIVATE NLopt::nlopt_cxx)
  else()
    target_link_libraries(washout_optimum PUBLIC washout_replay washout_tune washout_omct
                          PRIVATE NLopt::nlopt)
  endif()
  washout_add_warnings(washout_optimum)
endif()

set(cli_sources cli/main.cpp cli/options.cpp cli/replay.cpp cli/report.cpp cli/compare.cpp
    cli/sweep.cpp cli/omct.cpp cli/score.cpp cli/convert.cpp cli/lists.cpp)
set(cli_libraries washout_replay washout_omct CLI11::CLI11)
if(WASHOUT_BUILD_JUDGES)
  list(APPEND cli_sources cli/tune.cpp cli/optimum.cpp cli/judge.cpp)
  list(APPEND cli_libraries washout_tune washout_optimum)
endif()
if(WASHOUT_BUILD_LIVE)
  list(APPEND cli_sources cli/live.cpp)
  list(APPEND cli_libraries washout_live)
endif()
add_executable(washout-cli ${cli_sources})
set_target_properties(washout-cli PROPERTIES OUTPUT_NAME washout)
target_link_libraries(washout-cli PRIVATE ${cli_libraries})
# The subcommands built (main.cpp's list): WASHOUT_BUILD_JUDGES, WASHOUT_BUILD_LIVE.
target_compile_definitions(washout-cli PRIVATE
  WASHOUT_HAVE_JUDGES=$<BOOL:${WASHOUT_BUILD_JUDGES}> WASHOUT_HAVE_LIVE=$<BOOL:${WASHOUT_BUILD_LIVE}>)
# The CLI's files are glue (options, output), the work is in the libraries: -O1 compiles
# them in half the time of -O3 (CLI11's inline code is generated in every one of them).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  target_compile_options(washout-cli PRIVATE $<$<CONFIG:Release>:-O1>)
endif()
# The headers all but one of its files include (CLI11, the options, the CSV layer), compiled
# once: each file in two thirds of the time (GCC; half with clang, which also instantiates
# their templates once).
target_precompile_headers(washout-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli/command.hpp
                          ${CMAKE_CURRENT_SOURCE_DIR}/cli/options.hpp ${CMAKE_CURRENT_SOURCE_DIR}/io/csv.hpp)
target_compile_definitions(washout-cli PRIVATE
  WASHOUT_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools" WASHOUT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
washout_add_warnings(washout-cli)

# The Python module (WASHOUT_BUILD_PYTHON).
if(WASHOUT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
