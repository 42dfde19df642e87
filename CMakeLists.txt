cmake_minimum_required(VERSION 3.21)
project(washout VERSION 0.1.0 DESCRIPTION "Quasi-optimum six-degree-of-freedom motion-simulator washout"
        LANGUAGES CXX)

option(WASHOUT_BUILD_TOOLS "Build the tools of src/ (aircraft, CSV, replays, the washout CLI)" ${PROJECT_IS_TOP_LEVEL})
option(WASHOUT_BUILD_TESTS "Build the unit tests (needs the tools)" ${PROJECT_IS_TOP_LEVEL})
option(WASHOUT_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(WASHOUT_BUILD_LONG_TESTS "Build the long suite's test executables (with the tests)" ON)
option(WASHOUT_BUILD_OPTIMISER_TESTS "Build the test executables of the optimiser's searches (with the tests)" ON)
option(WASHOUT_BUILD_VERDICT_TESTS "Build the test executables of verdicts on whole recorded flights (with the tests)" ON)
option(WASHOUT_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" OFF)
option(WASHOUT_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
option(WASHOUT_BUILD_C_API "Build the C interface washout::washout_c (shared) and washout_c_static (needs the tools' libraries)" ${PROJECT_IS_TOP_LEVEL})
option(WASHOUT_BUILD_APP "Build the application layer washout::app (the motion system, preset and machine files; needs nlohmann-json)" ON)
option(WASHOUT_BUILD_PYTHON "Build the Python module washout (pybind11, numpy; needs the tools)" OFF)
option(WASHOUT_BUILD_JUDGES "Build tune, the offline optimum and the judge (need NLopt: Debian's libnlopt-cxx-dev)" ON)
option(WASHOUT_BUILD_LIVE "Build the live bridge (washout live, washout control)" ON)
option(WASHOUT_WARNINGS_AS_ERRORS "Treat warnings on the project's own targets as errors" OFF)

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()

include(GNUInstallDirs)
include(cmake/WashoutWarnings.cmake)

configure_file(include/washout/version.hpp.in ${PROJECT_BINARY_DIR}/include/washout/version.hpp @ONLY)

# The core: header-only.
add_library(washout INTERFACE)
add_library(washout::washout ALIAS washout)
target_compile_features(washout INTERFACE cxx_std_17)
target_include_directories(washout INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(washout INTERFACE Eigen3::Eigen)

if(WASHOUT_BUILD_APP OR WASHOUT_BUILD_TOOLS OR WASHOUT_BUILD_TESTS OR WASHOUT_BUILD_EXAMPLES
   OR WASHOUT_BUILD_BENCHMARKS OR WASHOUT_BUILD_FUZZERS OR WASHOUT_BUILD_C_API)
  add_subdirectory(src)
endif()

if(WASHOUT_BUILD_C_API)
  add_subdirectory(src/c)
endif()

if(WASHOUT_BUILD_TESTS)
  enable_testing()
  if(WIN32)
    add_subdirectory(tests/windows)  # the unit tests that build there, run under wine
  else()
    add_subdirectory(tests)
  endif()
endif()

if(WASHOUT_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()

if(WASHOUT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(WASHOUT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# The Windows build as one zip: `cmake --build --preset windows --target package-windows`
# (cmake/windows_zip.cmake; README "Windows").
if(WIN32 AND WASHOUT_BUILD_C_API AND TARGET washout-cli)
  set(windows_zip_name washout-${PROJECT_VERSION}-windows-x86_64)
  add_custom_target(package-windows
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
            -DNAME=${windows_zip_name} -DCLI=$<TARGET_FILE:washout-cli> -DDLL=$<TARGET_FILE:washout_c>
            -DIMPORT_LIB=$<TARGET_LINKER_FILE:washout_c> -DSTATIC_LIB=$<TARGET_FILE:washout_c_static>
            -P ${PROJECT_SOURCE_DIR}/cmake/windows_zip.cmake
    DEPENDS washout-cli washout_c washout_c_static
    BYPRODUCTS ${PROJECT_BINARY_DIR}/${windows_zip_name}.zip
    COMMENT "Zipping the Windows build"
    VERBATIM)
endif()

# Install: headers, targets, a config file and a version file.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/washout DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp"
        PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/washout/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/washout)
install(TARGETS washout EXPORT washoutTargets)
# What a host runs to feed the live bridge: DCS World's exporter (docs/hosts.md).
install(FILES data/dcs/Export.lua DESTINATION ${CMAKE_INSTALL_DATADIR}/washout/dcs)
if(WASHOUT_BUILD_C_API)
  install(TARGETS washout_c washout_c_static EXPORT washoutTargets)
endif()
install(EXPORT washoutTargets NAMESPACE washout:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/washout)
configure_package_config_file(cmake/washoutConfig.cmake.in
  ${PROJECT_BINARY_DIR}/washoutConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/washout)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/washoutConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/washoutConfig.cmake ${PROJECT_BINARY_DIR}/washoutConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/washout)
