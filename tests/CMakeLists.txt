find_package(GTest REQUIRED)
include(GoogleTest)

# Labels: "long" (the long preset, once in CI: whole executables or tests defined as long,
# never picked by name), "optimiser" (runs NLopt's searches: left out of the sanitizer run,
# where they take tens of minutes), "verdict" (a verdict on whole recorded flights, such as
# better than no motion or inside the machine on every held-out flight: the code they run,
# the other tests run; not built in the sanitizer build). The everyday suite is everything
# not "long".

# The programs and Python modules the tests shell out to, found here: a missing one stops
# the configure, not a test later, and tests/packages_cover_build.sh sees their packages.
find_program(WASHOUT_GAWK gawk REQUIRED)  # judge_cli.sh
find_program(WASHOUT_GNU_TIME time PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)  # long_run.sh
find_program(WASHOUT_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(python_modules matplotlib)  # the figures
if(WASHOUT_BUILD_PYTHON)
  list(APPEND python_modules numpy pytest)
endif()
foreach(module ${python_modules})
  if(NOT WASHOUT_PYTHON_${module})
    execute_process(COMMAND ${WASHOUT_SYSTEM_PYTHON} -c "import ${module}; print(${module}.__file__, end='')"
                    OUTPUT_VARIABLE file RESULT_VARIABLE failed ERROR_QUIET)
    if(failed)
      message(FATAL_ERROR "${WASHOUT_SYSTEM_PYTHON} has no module ${module} (tools/debian/packages.txt)")
    endif()
    set(WASHOUT_PYTHON_${module} ${file} CACHE FILEPATH "The ${module} module of ${WASHOUT_SYSTEM_PYTHON}")
  endif()
endforeach()

# A test executable's own file at -O1 in the release build (the libraries it links keep
# -O3): a check needs the code's arithmetic, which -O1 keeps bit for bit (no fast-math, no
# FMA on x86-64's baseline), not its last speed, and compiles in less time.
function(washout_test_options name)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  washout_add_warnings(${name})
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  endif()
endfunction()

# One test executable per public header (tests mirror include/washout/).
function(washout_add_gtest name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE washout::washout GTest::gtest_main)
  washout_test_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# A test of a compiled target of src/ that reads the files of data/; LABELS label all of
# its tests (a long executable: LABELS long).
function(washout_add_data_test name library)
  cmake_parse_arguments(A "NO_DISCOVERY" "" "LABELS" ${ARGN})
  if("long" IN_LIST A_LABELS AND NOT WASHOUT_BUILD_LONG_TESTS)
    return()  # the sanitizer build: the long suite is run in release only
  endif()
  if("optimiser" IN_LIST A_LABELS AND NOT WASHOUT_BUILD_OPTIMISER_TESTS)
    return()  # the sanitizer build: the optimiser's searches are run in release only
  endif()
  if("verdict" IN_LIST A_LABELS AND NOT WASHOUT_BUILD_VERDICT_TESTS)
    return()  # the sanitizer build: the verdicts on whole flights are run in release only
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE WASHOUT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  washout_test_options(${name})
  if(A_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${A_LABELS}" TIMEOUT 1500)
  elseif(NOT A_NO_DISCOVERY)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

foreach(t frames_test sensed_test laws_test penalties_test parameters_test
          linear_test stepper_test property_test classical_test machine_test limiter_test heading_test
          vestibular_test referee_test sincos_test platform_test seat_mover_test projection_test)
  washout_add_gtest(${t})
endforeach()

# A step allocates nothing: Eigen's run-time malloc check is on in this one.
target_compile_definitions(stepper_test PRIVATE EIGEN_RUNTIME_NO_MALLOC)

# The parameter table and preset files (src/app).
add_executable(parameter_table_test parameter_table_test.cpp)
target_link_libraries(parameter_table_test PRIVATE washout_app GTest::gtest_main)
target_compile_definitions(parameter_table_test PRIVATE WASHOUT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
washout_test_options(parameter_table_test)
gtest_discover_tests(parameter_table_test DISCOVERY_TIMEOUT 60)

# The reference aircraft and its trajectory files.
add_executable(aircraft_test aircraft_test.cpp)
target_link_libraries(aircraft_test PRIVATE washout_aircraft washout_io GTest::gtest_main)
target_compile_definitions(aircraft_test PRIVATE WASHOUT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
washout_test_options(aircraft_test)
gtest_discover_tests(aircraft_test DISCOVERY_TIMEOUT 60)

add_test(NAME Trajectories.RegenerateByteForByte
         COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:washout-trajectories>
                 -DDATA=${PROJECT_SOURCE_DIR}/data -DOUT=${CMAKE_CURRENT_BINARY_DIR}/regenerated
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_regenerated.cmake)
add_test(NAME Trajectories.UnknownTaskIsRefused COMMAND washout-trajectories --task cruise --out ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(Trajectories.UnknownTaskIsRefused PROPERTIES WILL_FAIL TRUE)
add_test(NAME Trajectories.NegativeDurationIsRefused COMMAND washout-trajectories --duration -3 --out ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(Trajectories.NegativeDurationIsRefused PROPERTIES WILL_FAIL TRUE)
add_test(NAME Trajectories.ZeroStepIsRefused COMMAND washout-trajectories --step 0 --out ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(Trajectories.ZeroStepIsRefused PROPERTIES WILL_FAIL TRUE)

# Replays and the command-line tool.
add_executable(replay_test replay_test.cpp)
target_link_libraries(replay_test PRIVATE washout_replay washout_omct GTest::gtest_main)
target_compile_definitions(replay_test PRIVATE WASHOUT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
washout_test_options(replay_test)
gtest_discover_tests(replay_test DISCOVERY_TIMEOUT 60)

# A rotary hexapod the test writes itself, replayed through the CLI: the crank columns are
# issue 40's formula of the output poses, inside every crank limit (tests/rotary_replay.py).
add_test(NAME RotaryHexapod.CliCranksAreTheFormula
         COMMAND ${WASHOUT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/rotary_replay.py
                 $<TARGET_FILE:washout-cli> ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/rotary)

# The live bridge's logic, on a recorded JSBSim stream.
washout_add_data_test(live_test washout_live)
# Who may move the seat: the bridge's logic attacked, datagram by datagram.
washout_add_data_test(live_security_test washout_live)
# The platform's formats against their vendors' documents; the serial sink through a pty.
washout_add_data_test(platform_output_test washout_live)
# The same over UDP sockets on loopback: the CLI, tools/udp/replay.py (any python3).
add_test(NAME Live.LoopbackStreamIsTheOfflineReplay
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_loopback.sh $<TARGET_FILE:washout-cli>
                 ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/tools)
# Mostly waiting on sockets and timers: started first (COST), beside the rest; alone under
# the sanitizers, where the bridge is several times slower and a late frame beyond the
# watchdog would (rightly) park the machine and change the log.
set_tests_properties(Live.LoopbackStreamIsTheOfflineReplay PROPERTIES TIMEOUT 120 COST 1000)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set_tests_properties(Live.LoopbackStreamIsTheOfflineReplay PROPERTIES RUN_SERIAL TRUE)
endif()
# Who may move the seat (docs/hosts.md, "Threat model"): the bridge attacked on loopback,
# the platform's stream captured at its socket (tests/live_attacks.py, any python3), one
# test a scenario.  Timed against the wall clock: not under the sanitizers (the bridge's
# logic is there in live_test).
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  foreach(scenario estop estop-early second-sender stale flood tiny-step status-flood bind)
    add_test(NAME Live.Attack.${scenario}
             COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/live_attacks.py $<TARGET_FILE:washout-cli>
                     ${PROJECT_SOURCE_DIR}/data ${scenario})
    set_tests_properties(Live.Attack.${scenario} PROPERTIES TIMEOUT 60 COST 800)
  endforeach()
endif()
# The platform's side of the socket: each packet captured with its arrival time
# (tools/udp/record.py --arrival) while tools/udp/adversary.py plays a misbehaving host, and
# platform_check holds the stream to the machine's limits at the platform's tick.
add_test(NAME Tools.RecordWaitsForALateSender
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/udp_record.sh ${PROJECT_SOURCE_DIR}/tools)
add_executable(platform_check platform_check.cpp)
target_link_libraries(platform_check PRIVATE washout_machine_file washout::washout)
washout_add_warnings(platform_check)
# Every day 6 s of each host, four at a time; the long suite 12 s.  Not serial: the limits
# are checked packet by packet (by SEQ), whatever the load.  Not under the sanitizers (a
# minute of wall clock there): the socket loop is (Live.LoopbackStreamIsTheOfflineReplay),
# and the bridge's packets at the tick are in live_test.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_test(NAME Live.PlatformStreamInsideTheMachine
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/platform_socket.sh $<TARGET_FILE:washout-cli>
                   ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/tools $<TARGET_FILE:platform_check>)
  set_tests_properties(Live.PlatformStreamInsideTheMachine PROPERTIES TIMEOUT 300 COST 900
                       ENVIRONMENT "PLATFORM_SECONDS=6;PLATFORM_JOBS=4")
endif()
# X-Plane's documented packets (RREF replies to the bridge's own subscriptions, and DATA
# rows) from a committed flight, over loopback (tools/xplane/send.py, any python3): the
# log is the offline replay of the recording, the platform's stream inside the machine.
# Timed against the wall clock: not under the sanitizers.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_test(NAME Live.XplaneDrivesTheBridge
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/xplane_live.sh $<TARGET_FILE:washout-cli>
                   ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/tools $<TARGET_FILE:platform_check>)
  set_tests_properties(Live.XplaneDrivesTheBridge PROPERTIES TIMEOUT 120 COST 900)
endif()
# DCS World's exporter itself (data/dcs/Export.lua) under lua5.1 with LuaSocket, against
# DCS's export functions stubbed to replay a committed flight (tests/dcs/stub.lua): the log
# is the offline replay of its recording, the platform's stream inside the machine.  Skips
# (77) without lua5.1 or lua-socket (tools/debian/optional-packages.txt).
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_test(NAME Live.DcsExportDrivesTheBridge
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dcs_live.sh $<TARGET_FILE:washout-cli>
                   ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/tools $<TARGET_FILE:platform_check>)
  set_tests_properties(Live.DcsExportDrivesTheBridge PROPERTIES TIMEOUT 120 COST 900
                       SKIP_RETURN_CODE 77)
endif()
# The per-actuator mapping at the serial port (a pty, tests/mapped_counts.py, any python3):
# every packet's counts those of the mapping's definition applied by the test to the machine
# log, on the crank rig (SMC3-style windows, inverts, offset), report-gantry (Motion4Sim,
# z up positive) and the 3-actuator seat (a Maestro, its own three channels only).  Timed
# against the wall clock: not under the sanitizers.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_test(NAME Live.MappedCountsAtTheSerialPort
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/mapped_counts.py $<TARGET_FILE:washout-cli>
                   ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/tools)
  set_tests_properties(Live.MappedCountsAtTheSerialPort PROPERTIES TIMEOUT 120 COST 800)
endif()
add_test(NAME Live.PlatformStreamInsideTheMachineLong
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/platform_socket.sh $<TARGET_FILE:washout-cli>
                 ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/tools $<TARGET_FILE:platform_check>)
set_tests_properties(Live.PlatformStreamInsideTheMachineLong PROPERTIES TIMEOUT 600
                     LABELS long ENVIRONMENT "PLATFORM_SECONDS=12;PLATFORM_JOBS=4")
# End to end with the real JSBSim, where Debian's flightgear package is installed.
if(EXISTS /usr/games/JSBSim AND EXISTS /usr/share/games/flightgear/Aircraft/c172p)
  add_test(NAME Live.JsbsimStreamsIntoTheBridge
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jsbsim_live.sh $<TARGET_FILE:washout-cli>
                   ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/tools)
  # Labelled long: under the sanitizers the bridge falls behind JSBSim's full-speed stream.
  set_tests_properties(Live.JsbsimStreamsIntoTheBridge PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 LABELS long)
  # The platform's packets at their socket, from JSBSim in real time at 20 and 120 Hz.
  add_test(NAME Live.JsbsimPlatformStreamInsideTheMachine
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jsbsim_platform.sh $<TARGET_FILE:washout-cli>
                   ${PROJECT_SOURCE_DIR}/tools $<TARGET_FILE:platform_check> 15)
  set_tests_properties(Live.JsbsimPlatformStreamInsideTheMachine PROPERTIES
                       TIMEOUT 300 LABELS long SKIP_RETURN_CODE 77)
endif()
# And with a running FlightGear, where its package and Xvfb are installed (skipped when
# FlightGear flies fewer than 50 frames: it is not always stable here). Run alone: its
# software rendering beside the optimum's two threads left FlightGear sending 69 datagrams
# in 150 s, none a frame (and the test skipped).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN AND EXISTS /usr/games/fgfs)
  add_test(NAME Live.FlightgearStreamsIntoTheBridge
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flightgear_live.sh $<TARGET_FILE:washout-cli>
                   ${PROJECT_SOURCE_DIR}/tools $<TARGET_FILE:platform_check>)
  set_tests_properties(Live.FlightgearStreamsIntoTheBridge PROPERTIES
                       RUN_SERIAL TRUE TIMEOUT 400 LABELS long SKIP_RETURN_CODE 77)
endif()

set(cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${cli_dir})
file(WRITE ${cli_dir}/bad_cell.csv "t,phi,theta,psi,ax,ay,az,p,q,r\n0,0,0,0,1,0,0,0,0,0\n0.05,0,x,0,1,0,0,0,0,0\n")
file(WRITE ${cli_dir}/non_uniform.csv "t,phi,theta,psi,ax,ay,az,p,q,r\n0,0,0,0,1,0,0,0,0,0\n0.05,0,0,0,1,0,0,0,0,0\n0.2,0,0,0,1,0,0,0,0,0\n")
function(washout_cli_test name)
  cmake_parse_arguments(A "EXPECT_FAIL" "REGEX;CONTAINS_FILE;CONTAINS_REGEX" "CMD;EXISTS;ABSENT" ${ARGN})
  # A ';' in a pattern splits it: the check would test only its first part.
  if(A_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "CLI.${name}: stray arguments (a ';' in a pattern?): ${A_UNPARSED_ARGUMENTS}")
  endif()
  string(REPLACE ";" "|" cmd "${A_CMD}")
  add_test(NAME CLI.${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_FAIL=${A_EXPECT_FAIL}
           "-DREGEX=${A_REGEX}" "-DEXISTS=${A_EXISTS}" "-DABSENT=${A_ABSENT}"
           "-DCONTAINS_FILE=${A_CONTAINS_FILE}" "-DCONTAINS_REGEX=${A_CONTAINS_REGEX}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
endfunction()
set(cli $<TARGET_FILE:washout-cli>)
set(data ${PROJECT_SOURCE_DIR}/data)
washout_cli_test(ReplayWithPreset CMD ${cli} replay ${data}/pullup.csv -o ${cli_dir}/ok.csv --preset pullup-case2-T10
                 REGEX "601 rows. peak" EXISTS ${cli_dir}/ok.csv)
washout_cli_test(ReplayWithExplicitParameters CMD ${cli} replay ${data}/landing.csv -o ${cli_dir}/ok2.csv
                 --T 10 --eps 0.085 --k 130 --d 15,10,15 --mode listing REGEX "1101 rows" EXISTS ${cli_dir}/ok2.csv)
washout_cli_test(OverrideAfterPreset CMD ${cli} replay ${data}/landing.csv -o ${cli_dir}/ok3.csv
                 --preset landing-case1-T10 --fit-eps 10 REGEX "smallest eps keeping the peak excursion within 10 ft")
washout_cli_test(MissingParameterWithoutPreset EXPECT_FAIL CMD ${cli} replay ${data}/landing.csv -o ${cli_dir}/no.csv --T 10
                 REGEX "--eps: required without --preset" ABSENT ${cli_dir}/no.csv)
washout_cli_test(UnknownPreset EXPECT_FAIL CMD ${cli} replay ${data}/landing.csv -o ${cli_dir}/no.csv --preset landing-case9-T1
                 REGEX "unknown preset" ABSENT ${cli_dir}/no.csv)
washout_cli_test(UnknownOption EXPECT_FAIL CMD ${cli} replay ${data}/landing.csv -o ${cli_dir}/no.csv --speed 3
                 REGEX "--speed" ABSENT ${cli_dir}/no.csv)
washout_cli_test(NonNumericCell EXPECT_FAIL CMD ${cli} replay ${cli_dir}/bad_cell.csv -o ${cli_dir}/no.csv --preset landing-case1-T10
                 REGEX "bad_cell.csv:3:3: 'x' in column 'theta' is not a number" ABSENT ${cli_dir}/no.csv)
washout_cli_test(NonUniformStep EXPECT_FAIL CMD ${cli} replay ${cli_dir}/non_uniform.csv -o ${cli_dir}/no.csv --preset landing-case1-T10
                 REGEX "non_uniform.csv:4:1: .*not uniform" ABSENT ${cli_dir}/no.csv)
washout_cli_test(MissingFile EXPECT_FAIL CMD ${cli} replay ${cli_dir}/nothing.csv -o ${cli_dir}/no.csv --preset landing-case1-T10
                 REGEX "nothing.csv:0:0: cannot open file" ABSENT ${cli_dir}/no.csv)
washout_cli_test(Presets CMD ${cli} presets REGEX "tracking-case2-T40 +3-8")
washout_cli_test(ReportOnePreset CMD ${cli} report --only pullup-case1-T10 --out ${cli_dir}/report --no-figures
                 REGEX "1 replays" EXISTS ${cli_dir}/report/pullup-case1-T10.csv ${cli_dir}/report/summary.md ${cli_dir}/report/summary.csv
                 CONTAINS_FILE ${cli_dir}/report/summary.md CONTAINS_REGEX "[|] pullup-case1-T10 [|] 3-28 [|]")
washout_cli_test(ReportOnePresetWithFigure CMD ${cli} report --only pullup-case2-T10 --out ${cli_dir}/report_fig
                 REGEX "pullup-case2-T10.png" EXISTS ${cli_dir}/report_fig/pullup-case2-T10.png)

# Machines on the command line.
washout_cli_test(Machines CMD ${cli} machines REGEX "report-gantry +gantry.*hexapod-generic +hexapod.*rotary-hexapod-diy +rotary-hexapod")
washout_cli_test(MachineKeys CMD ${cli} machine-keys REGEX "`axes.psi.acceleration` . gantry .*`angle_max` . hexapod ")
washout_cli_test(ReplayOnGantry CMD ${cli} replay ${data}/landing.csv -o ${cli_dir}/gantry.csv --preset landing-case2-T10
                 --machine report-gantry --summary ${cli_dir}/gantry.json
                 REGEX "machine report-gantry: the limit stage acted on [0-9]+ of 1101 rows"
                 CONTAINS_FILE ${cli_dir}/gantry.csv CONTAINS_REGEX "^t,x_c,[^\n]*,x_law,y_law,z_law,phi_law,theta_law,psi_law,limited\n")
# The referee on the gantry replay's command file (the replay above is its fixture).
set_tests_properties(CLI.ReplayOnGantry PROPERTIES FIXTURES_SETUP gantry_commands)
washout_cli_test(ScoreCommandFile CMD ${cli} score ${data}/landing.csv ${cli_dir}/gantry.csv --machine report-gantry
                 --summary ${cli_dir}/score.json
                 REGEX "1101 rows, 0 outside its limits.*perceived error [(]jnd, in thresholds[)]: total [0-9.]+ [(]false cues [0-9.]+, missing [0-9.]+, scaled [0-9.]+[)]. cab held at neutral [0-9.]+"
                 CONTAINS_FILE ${cli_dir}/score.json CONTAINS_REGEX "\"normalised_score\": null.*\"perceived_error\": {.*\"total\": [0-9.]+")
set_tests_properties(CLI.ScoreCommandFile PROPERTIES FIXTURES_REQUIRED gantry_commands)
washout_cli_test(ScoreNeedsAMachine EXPECT_FAIL CMD ${cli} score ${data}/landing.csv ${cli_dir}/gantry.csv
                 REGEX "--machine is required")
washout_cli_test(Omct CMD ${cli} omct --machine hexapod-generic --preset landing-case2-stable --out ${cli_dir}/omct
                 REGEX "10 tests x 12 frequencies on hexapod-generic.*surge-pitch"
                 EXISTS ${cli_dir}/omct/omct.csv ${cli_dir}/omct/omct-pitch-pitch.png ${cli_dir}/omct/omct-heave-heave.png
                 CONTAINS_FILE ${cli_dir}/omct/omct.csv CONTAINS_REGEX "^test,input,output,omega,gain,gain_db,phase_deg,amplitude,coherence,linearity,realised_gain,realised_phase_deg,flag\npitch-pitch,pitch,q,0[.]1,")
washout_cli_test(OmctNeedsAMachine EXPECT_FAIL CMD ${cli} omct --preset landing-case2-stable --out ${cli_dir}/omct_no
                 REGEX "--machine")
add_test(NAME CLI.OptimumIsScoredAsTheOptimiserScoredIt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optimum_cli.sh ${cli} ${data} ${cli_dir}/optimum)
set_tests_properties(CLI.OptimumIsScoredAsTheOptimiserScoredIt PROPERTIES LABELS optimiser)
add_test(NAME CLI.FlippedGimbalAnglesAreFalseCues
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flipped_cues.sh ${cli} ${data} ${cli_dir}/flipped)
add_test(NAME CLI.AMissedCueCostsWhatASpuriousOneDoes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/missed_and_spurious.sh ${cli} ${cli_dir}/missed)
add_test(NAME CLI.PresetsRecommendedReplays
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/recommended_cli.sh ${cli} ${data} ${cli_dir}/recommended)
add_test(NAME CLI.TunedPresetReplays
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_cli.sh ${cli} ${data} ${cli_dir}/tune)
set_tests_properties(CLI.TunedPresetReplays PROPERTIES LABELS optimiser)
add_test(NAME CLI.JudgeScoresAsDefined
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/judge_cli.sh ${cli} ${data} ${cli_dir}/judge)
# 3 s in the release build; under ASan + UBSan the optimiser's ten runs took over 20 minutes.
set_tests_properties(CLI.JudgeScoresAsDefined PROPERTIES LABELS "long;optimiser")
washout_cli_test(ReplayOnHexapodSummary CMD ${cli} replay ${data}/jsbsim/steep-turn.jsbsim.csv --format jsbsim
                 -o ${cli_dir}/hexapod.csv --preset landing-case1-T10 --machine hexapod-generic --summary ${cli_dir}/hexapod.json
                 REGEX "14762 rows"
                 CONTAINS_FILE ${cli_dir}/hexapod.json CONTAINS_REGEX "\"leg_accel_max\": 20.0,.*\"limited_fraction\": 0[.][0-9]+")
washout_cli_test(ReplayMachineFile CMD ${cli} replay ${data}/pullup.csv -o ${cli_dir}/file.csv --preset pullup-case1-T10
                 --machine ${data}/machines/hexapod-generic.json REGEX "machine hexapod-generic"
                 CONTAINS_FILE ${cli_dir}/file.csv CONTAINS_REGEX "limited,leg_1,leg_2,leg_3,leg_4,leg_5,leg_6\n")
washout_cli_test(UnknownMachine EXPECT_FAIL CMD ${cli} replay ${data}/landing.csv -o ${cli_dir}/no.csv --preset landing-case1-T10
                 --machine crane REGEX "'crane' is neither a built-in machine" ABSENT ${cli_dir}/no.csv)
washout_cli_test(ConvertJsbsim CMD ${cli} convert ${data}/jsbsim/stall.jsbsim.csv -o ${cli_dir}/stall.csv
                 REGEX "11642 rows" CONTAINS_FILE ${cli_dir}/stall.csv CONTAINS_REGEX "\nt,phi,theta,psi,ax,ay,az,p,q,r\n")
# data/jsbsim/ keeps JSBSim's logs alone: each, converted, replays byte for byte as the log.
add_test(NAME CLI.ConvertedLogReplaysAsTheLog
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/converted_log_cli.sh ${cli} ${data} ${cli_dir}/converted)
washout_cli_test(ReportOnMachine CMD ${cli} report --only landing-case1-T10 --out ${cli_dir}/report_m --no-figures --machine report-gantry
                 REGEX "1 replays" CONTAINS_FILE ${cli_dir}/report_m/summary.md CONTAINS_REGEX "Machine: report-gantry")

washout_cli_test(HeadingWashout CMD ${cli} replay ${data}/jsbsim/holding.jsbsim.csv --format jsbsim -o ${cli_dir}/hold.csv
                 --preset landing-case1-T10 --heading washout --yaw-washout 0.032Hz --attitude-return 4
                 --machine report-gantry REGEX "78842 rows")
# A stabilised preset on a real flight: listed, and the limit stage never acts.
washout_cli_test(StablePresetsListed CMD ${cli} presets REGEX "pullup-case2-stable +3-29")
washout_cli_test(StablePresetOnRealTurn CMD ${cli} replay ${data}/jsbsim/steep-turn.jsbsim.csv
                 --format jsbsim --preset tracking-case2-stable --machine report-gantry -o ${cli_dir}/stable.csv
                 REGEX "the limit stage acted on 0 of 14762 rows")
washout_cli_test(ClassicalNeedsNoQuasiOptimumParameter CMD ${cli} replay ${data}/landing.csv -o ${cli_dir}/cl.csv
                 --algorithm classical --heading washout --machine hexapod-generic REGEX "false cues")
washout_cli_test(YawWashoutUnit EXPECT_FAIL CMD ${cli} replay ${data}/landing.csv -o ${cli_dir}/no.csv --preset landing-case1-T10
                 --heading washout --yaw-washout 3rpm REGEX "unit 'rpm' is not Hz or rad/s" ABSENT ${cli_dir}/no.csv)

# Listing mode against the FORTRAN listing itself, where a Fortran compiler is found
# (.ci/run installs gfortran).
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  add_library(washfl_fortran STATIC fortran/washfl.f)
  target_compile_options(washfl_fortran PRIVATE -O2 -std=legacy)
  add_executable(listing_fortran_test listing_fortran_test.cpp)
  target_link_libraries(listing_fortran_test PRIVATE washout_replay washfl_fortran GTest::gtest_main)
  target_include_directories(listing_fortran_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(listing_fortran_test PRIVATE WASHOUT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  washout_add_warnings(listing_fortran_test)
  gtest_discover_tests(listing_fortran_test DISCOVERY_TIMEOUT 60)
else()
  message(STATUS "No Fortran compiler: the listing-versus-FORTRAN test is not built")
endif()
washout_cli_test(SweepGrid CMD ${cli} sweep ${data}/landing.csv ${data}/pullup.csv -o ${cli_dir}/sweep.csv
                 --preset landing-case1-T10 --vary eps=0.01,0.1 --vary T=2:20:3 --threads 2
                 REGEX "6 parameter sets x 2 trajectories on 2 threads" EXISTS ${cli_dir}/sweep.csv
                 CONTAINS_FILE ${cli_dir}/sweep.csv CONTAINS_REGEX "5,[^,]*pullup.csv,20,0.1,")
washout_cli_test(SweepLanesRefused EXPECT_FAIL CMD ${cli} sweep ${data}/landing.csv -o ${cli_dir}/nosweep.csv
                 --preset landing-case1-T10 --vary T=2,10 --lanes 3 REGEX "--lanes" ABSENT ${cli_dir}/nosweep.csv)
washout_cli_test(SweepUnknownParameter EXPECT_FAIL CMD ${cli} sweep ${data}/landing.csv -o ${cli_dir}/nosweep.csv
                 --preset landing-case1-T10 --vary speed=1,2 REGEX "unknown parameter 'speed'" ABSENT ${cli_dir}/nosweep.csv)
washout_cli_test(SweepInvalidValue EXPECT_FAIL CMD ${cli} sweep ${data}/landing.csv -o ${cli_dir}/nosweep.csv
                 --preset landing-case1-T10 --vary T=-1 REGEX "T = -1 is invalid" ABSENT ${cli_dir}/nosweep.csv)

# Reliability: an interrupted replay leaves no partial file; an hour at 1 kHz streams in
# bounded memory (label "long"; everyday, six minutes of it). Label "memory": the peak
# resident size is the program's only without the sanitizers (ASan's shadow and quarantine
# are hundreds of MB), so the sanitizer preset leaves these out.
add_test(NAME Reliability.InterruptLeavesNoPartialFile COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sigint.sh $<TARGET_FILE:washout-cli>)
set_tests_properties(Reliability.InterruptLeavesNoPartialFile PROPERTIES TIMEOUT 120)
add_test(NAME Reliability.HourAt1kHzInBoundedMemory COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/long_run.sh $<TARGET_FILE:washout-cli>)
set_tests_properties(Reliability.HourAt1kHzInBoundedMemory PROPERTIES LABELS "long;memory" TIMEOUT 300)
add_test(NAME Reliability.SixMinutesAt1kHzInBoundedMemory
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/long_run.sh $<TARGET_FILE:washout-cli> 360000)
set_tests_properties(Reliability.SixMinutesAt1kHzInBoundedMemory PROPERTIES LABELS memory)
washout_cli_test(ReplayClassical CMD ${cli} replay ${data}/landing.csv -o ${cli_dir}/classical.csv --preset landing-case1-T10
                 --algorithm classical REGEX "false cues" EXISTS ${cli_dir}/classical.csv)
washout_cli_test(Compare CMD ${cli} compare --out ${cli_dir}/compare --no-figures REGEX "comparison.md"
                 CONTAINS_FILE ${cli_dir}/compare/comparison.md CONTAINS_REGEX "[|] pullup [|] classical [|]")

# The pipeline on the built-in machines, over the recorded flights of data/ (the
# exhaustive sweep over laws and flights: pipeline_long_test).
washout_add_data_test(pipeline_test washout_replay)
# The seat movers on the held-out flights with their recommended presets: better than none.
washout_add_data_test(seat_flights_test washout_replay LABELS verdict)
# Every built-in machine on the held-out flights with its recommended preset (the judges'
# library resolves it, as `washout presets --recommended` does): inside, from and back to park.
washout_add_data_test(recommended_flights_test washout_optimum LABELS verdict)
washout_add_data_test(pipeline_long_test washout_replay LABELS long)

# A washout fit for the machine: the stabilised presets (their ε fitted on the tasks) and
# the classical (on every flight: washout_fit_long_test).
washout_add_data_test(presets_test washout_replay)
washout_add_data_test(batch_test washout_replay)
washout_add_data_test(washout_fit_test washout_replay LABELS verdict)
washout_add_data_test(washout_fit_long_test washout_replay LABELS long)

# Host conventions, against constructions and the recorded JSBSim logs of data/jsbsim/.
washout_add_data_test(hosts_test washout_replay)
washout_add_data_test(tune_test washout_tune LABELS optimiser)

# The offline optimum (src/judges/optimum); against every washout on the whole of every task and
# JSBSim flight: optimum_long_test.
washout_add_data_test(optimum_test washout_optimum LABELS optimiser)
# The judge's analysis (src/judges/judge_report): its summaries and tables on hand-built ones.
washout_add_data_test(judge_report_test washout_optimum)
if(TARGET optimum_test)
  target_link_libraries(optimum_test PRIVATE washout_tune)
endif()
# One motion system: the tuned files replay as tuned and as judged; every tune knob moves E.
washout_add_data_test(one_system_test washout_optimum)
target_link_libraries(one_system_test PRIVATE washout_tune)
# (One label: gtest_discover_tests passes a list of labels on split; "long" is never run
# under the sanitizers anyway.)
washout_add_data_test(optimum_long_test washout_optimum LABELS long)

# Machine files (src/machine), and the table of their keys that docs/machine.md shows.
washout_add_data_test(machine_file_test washout_machine_file)
washout_add_data_test(machine_keys_test washout_machine_file)
target_link_libraries(machine_keys_test PRIVATE washout_io)  # nlohmann/json, to edit files
target_compile_definitions(machine_keys_test PRIVATE WASHOUT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")

# The application layer's parallel-for.
add_executable(parallel_test parallel_test.cpp)
target_link_libraries(parallel_test PRIVATE washout_app GTest::gtest_main)
washout_test_options(parallel_test)
gtest_discover_tests(parallel_test DISCOVERY_TIMEOUT 60)

# The C interface's own tests (the hosts that get the CLI's numbers: examples/c_host).
if(WASHOUT_BUILD_C_API)
  add_executable(c_api_test c_api_test.cpp)
  target_link_libraries(c_api_test PRIVATE washout::washout_c washout::washout GTest::gtest_main)
  washout_test_options(c_api_test)
  gtest_discover_tests(c_api_test DISCOVERY_TIMEOUT 60)
endif()

# The Python module against the CLI (Debian's /usr/bin/python3, pytest, numpy).
if(WASHOUT_BUILD_PYTHON)
  add_test(NAME Python.Pytest
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.Pytest PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WASHOUT_CLI=$<TARGET_FILE:washout-cli>;WASHOUT_DATA=${PROJECT_SOURCE_DIR}/data")
endif()

# The layers of docs/architecture.md: which folder may include which.
add_test(NAME Architecture.IncludesFollowTheLayers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers.sh ${PROJECT_SOURCE_DIR})

# One motion system: pipelines and platform stages built in src/app/motion_system only, the
# algorithms' names in their one list, no file in src/ over 600 lines.
add_test(NAME Architecture.OneBuilder
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_builder.sh ${PROJECT_SOURCE_DIR})

# The one package list (tools/debian/) covers what this configure found, and the README's
# first command and .ci/run install it.
add_test(NAME Packages.ListCoversWhatTheBuildFound
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packages_cover_build.sh ${PROJECT_BINARY_DIR}/CMakeCache.txt
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Packages.ListCoversWhatTheBuildFound PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

