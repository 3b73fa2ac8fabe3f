# Compile options for every target of this project (libraries, CLI, tests, benchmarks, examples).
# Third-party headers reach us through imported targets, whose include directories CMake passes as
# SYSTEM (-isystem): their warnings never count against us.

# Warnings as errors by default on the toolchain CI uses (GCC 12), where the tree is known clean.
# A newer or different compiler may add warnings: there it is opt-in, so users' builds never break
# on a new warning (MCID_WERROR=ON turns it on anywhere).
set(mcid_werror_default OFF)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(mcid_werror_default ON)
endif()
option(MCID_WERROR "Treat compiler warnings in mcid's own code as errors" ${mcid_werror_default})

add_compile_options(-Wall -Wextra -Wpedantic)
if(MCID_WERROR)
  add_compile_options(-Werror)
endif()

# Sanitizers (CI's sanitizer stage: -DMCID_SANITIZE=address,undefined with a Debug build at -O1).
# Every report aborts (-fno-sanitize-recover), so a test that triggers one fails.
set(MCID_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list, e.g. address,undefined")
if(MCID_SANITIZE)
  add_compile_options(-fsanitize=${MCID_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MCID_SANITIZE})
endif()
