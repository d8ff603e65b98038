# Helpers that give every Ontogeny target the same warnings, sanitizers and test wiring.

function(ontogeny_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(ONTOGENY_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(ONTOGENY_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# ontogeny_library(NAME SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# One library per module; headers are included as "module/header.h" from src/.
function(ontogeny_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  ontogeny_target_options(${name})
endfunction()

# ontogeny_test(NAME SOURCES ... LIBS ...): one GoogleTest program, registered with CTest.
function(ontogeny_test name)
  if(NOT ONTOGENY_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  ontogeny_target_options(${name})
  set(env "")
  if(ONTOGENY_SANITIZE)
    # Fail on the first UBSan report, also in child processes, and ignore OSMesa's own leaks.
    set(env "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
            "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/cmake/lsan.supp")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "${env}")
endfunction()
