# Warnings for the project's own targets only (never for consumers of the library).
function(washout_add_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      # The same set as GCC's: its -Wconversion leaves out sign conversions in C++, clang's
      # includes them (the sanitizer build is clang's).
      target_compile_options(${target} PRIVATE -Wno-sign-conversion)
    endif()
    if(WASHOUT_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()
