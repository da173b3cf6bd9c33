# Sanitizer and fuzzing builds. Both instrument every target of the build (engine, plugins,
# program, tests), since a sanitizer only sees what it instrumented. Third-party libraries
# (VTK, CGAL's GMP/MPFR, Boost.Thread) come from Debian uninstrumented; ASan and UBSan still
# check our calls into them, and TSan sees their locking through the pthread interceptors.
#
#   POLYDEM_SANITIZE=address,undefined   the `asan` preset (ASan + UBSan)
#   POLYDEM_SANITIZE=thread              the `tsan` preset
#   POLYDEM_FUZZ=ON                      clang only: ASan + UBSan + libFuzzer coverage, and the
#                                        case reader's fuzz target (tests/fuzz/)
set(POLYDEM_SANITIZE "" CACHE STRING "Sanitizers for every target: empty, address,undefined or thread")
option(POLYDEM_FUZZ "Build the libFuzzer target of the case reader (needs clang)" OFF)

if(POLYDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "POLYDEM_FUZZ=ON needs clang (libFuzzer is part of clang): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14, or use tests/fuzz/run_fuzzer.sh")
  endif()
  if(POLYDEM_SANITIZE)
    message(FATAL_ERROR "POLYDEM_FUZZ=ON brings its own sanitizers; leave POLYDEM_SANITIZE empty")
  endif()
  # fuzzer-no-link: coverage counters everywhere, libFuzzer's main only in the fuzz target.
  set(polydem_sanitize_flags -fsanitize=fuzzer-no-link,address,undefined)
  set(polydem_link_flags -fsanitize=address,undefined)
elseif(POLYDEM_SANITIZE)
  set(polydem_sanitize_flags -fsanitize=${POLYDEM_SANITIZE})
  set(polydem_link_flags -fsanitize=${POLYDEM_SANITIZE})
endif()

if(polydem_sanitize_flags)
  if(POLYDEM_FUZZ OR POLYDEM_SANITIZE MATCHES "undefined")
    # A double that does not fit the integer it is cast to (a NaN cell index, say) is undefined
    # behaviour that g++ only checks when asked by name; clang's `undefined` already has it.
    list(APPEND polydem_sanitize_flags -fsanitize=float-cast-overflow)
    list(APPEND polydem_link_flags -fsanitize=float-cast-overflow)
  endif()
  # Every finding fails the test that hit it (UBSan would otherwise print and go on), stacks are
  # readable (frame pointers, line tables), and -O1 keeps the suite quick without inlining away
  # the frames a report names. -O1 comes after the build type's flags, so it wins.
  add_compile_options(${polydem_sanitize_flags} -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
  add_link_options(${polydem_link_flags})
  # Tests that compare against CGAL's exact kernel shrink their random samples under a sanitizer
  # (tests/support/sanitizer_scale.hpp): CGAL's lazy exact arithmetic, built -O1 with its
  # assertions on, costs ~75 ms a pair there, and 100,000 pairs would outlast CI.
  add_compile_definitions(POLYDEM_SANITIZED=1)
endif()
