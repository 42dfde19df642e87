# The C interface (include/washout/washout.h), shared and static, installed with the
# package.  The machine-file reader and the replay's parameter resolution are compiled
# in, so neither carries a dependency beyond the C++ runtime (nlohmann/json and Eigen are
# header-only).
find_package(nlohmann_json 3 REQUIRED)
add_library(washout_c_objects OBJECT washout_c.cpp ../machine/machine_file.cpp
                                     ../replay/replay.cpp ../io/csv.cpp)
set_target_properties(washout_c_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(washout_c_objects PRIVATE ../machine ../replay ../io)
target_link_libraries(washout_c_objects PRIVATE washout::washout nlohmann_json::nlohmann_json)
washout_add_warnings(washout_c_objects)

foreach(kind SHARED STATIC)
  if(kind STREQUAL SHARED)
    set(t washout_c)
  else()
    set(t washout_c_static)
  endif()
  add_library(${t} ${kind} $<TARGET_OBJECTS:washout_c_objects>)
  add_library(washout::${t} ALIAS ${t})
  set_target_properties(${t} PROPERTIES OUTPUT_NAME washout_c VERSION ${PROJECT_VERSION}
                                        SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${t} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()
# The static library needs the C++ runtime at link time, as a C or Fortran host links it.
target_link_libraries(washout_c_static INTERFACE stdc++ m)
