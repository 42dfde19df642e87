# The Python module `washout` (pybind11 and numpy from Debian), for Debian's
# /usr/bin/python3: importable from build/<preset>/python or the install prefix's
# lib/python3/dist-packages.
set(PYBIND11_FINDPYTHON ON)
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(washout_python washout_py.cpp)
set_target_properties(washout_python PROPERTIES OUTPUT_NAME washout
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(washout_python PRIVATE washout_replay)
install(TARGETS washout_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
