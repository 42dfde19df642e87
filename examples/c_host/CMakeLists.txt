# A host in C (and one in Fortran, if gfortran is there) that use washout through its C
# interface: from an installed package (default) or a source tree by add_subdirectory.
cmake_minimum_required(VERSION 3.21)
project(washout_c_host LANGUAGES C CXX)

set(WASHOUT_SOURCE_DIR "" CACHE PATH "Use this washout source tree by add_subdirectory instead of find_package")
if(TARGET washout::washout_c)
  # Built inside washout's own tree (examples/).
elseif(WASHOUT_SOURCE_DIR)
  add_subdirectory(${WASHOUT_SOURCE_DIR} washout)
else()
  find_package(washout 0.1 REQUIRED)
endif()

add_executable(washout_c_host main.c)
set_target_properties(washout_c_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(washout_c_host PRIVATE washout::washout_c)

# The same host against the static library: nothing to find at run time.
add_executable(washout_c_host_static main.c)
set_target_properties(washout_c_host_static PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(washout_c_host_static PRIVATE washout::washout_c_static)

include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  add_executable(washout_fortran_host ../fortran_host/washout.f90 ../fortran_host/host.f90)
  target_link_libraries(washout_fortran_host PRIVATE washout::washout_c)
endif()

# Inside washout's tree, with its tests: the hosts get the CLI's numbers, exactly.
if(TARGET washout-cli AND WASHOUT_BUILD_TESTS)
  set(hosts $<TARGET_FILE:washout_c_host> $<TARGET_FILE:washout_c_host_static>)
  if(TARGET washout_fortran_host)
    list(APPEND hosts $<TARGET_FILE:washout_fortran_host>)
  endif()
  add_test(NAME CInterface.HostsGetTheCliNumbers
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/c_host_matches_cli.sh
                   $<TARGET_FILE:washout-cli> ${CMAKE_CURRENT_BINARY_DIR}/runs
                   ${CMAKE_CURRENT_SOURCE_DIR}/../../data ${hosts})
endif()
