# Test programs end with one line "N passed, N failed" and exit non-zero on
# any failure.  CAPMOB_TEST_MULTIPLIER scales the random iterations.
function(capmob_test name)
  add_executable(${name} ${name}.c ${ARGN})
  target_link_libraries(${name} capmob)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

capmob_test(t-mode-paper paper.c)
capmob_test(t-limits paper.c)
capmob_test(t-tail)
capmob_test(t-precision)
capmob_test(t-tail-table)
capmob_test(t-term-range)
capmob_test(t-table-exact)
capmob_test(t-text)
capmob_test(t-time)
# The same test with the term code compiled to trap on any signed overflow
# (-fsanitize=signed-integer-overflow, trap on error: no runtime library, so
# this runs in the Release suite too): a wrapped product of n is a crash here,
# not a narrow wrong ball.  These objects take the place of the library's.
set(TRAP_SOURCES ${CMAKE_SOURCE_DIR}/src/series/self_term.c ${CMAKE_SOURCE_DIR}/src/series/term.c
  ${CMAKE_SOURCE_DIR}/src/modes/mode_solve.c ${CMAKE_SOURCE_DIR}/src/modes/lamb.c)
add_executable(t-term-range-trap t-term-range.c ${TRAP_SOURCES})
set_source_files_properties(${TRAP_SOURCES}
  TARGET_DIRECTORY t-term-range-trap
  PROPERTIES COMPILE_OPTIONS "-fsanitize=signed-integer-overflow;-fsanitize-undefined-trap-on-error")
target_link_libraries(t-term-range-trap capmob)
target_include_directories(t-term-range-trap PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME t-term-range-trap COMMAND t-term-range-trap)
capmob_test(t-io)
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh $<TARGET_FILE:capmob_cli>)
capmob_test(t-pair)
capmob_test(t-deformation)
capmob_test(t-planar)
capmob_test(t-terms)
capmob_test(t-physical)
capmob_test(t-peaks)
capmob_test(t-fraction paper.c)
capmob_test(t-double-honest)
if(CAPMOB_SANITIZE)
  # 500 of the 10^4 points under the sanitizers (the Release suite runs all)
  set_tests_properties(t-double-honest PROPERTIES ENVIRONMENT CAPMOB_TEST_MULTIPLIER=0.05)
endif()
add_test(NAME verify COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify.sh $<TARGET_FILE:capmob_cli>)
add_test(NAME run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:capmob_cli>)
add_test(NAME output-dir COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/outdir.sh $<TARGET_FILE:capmob_cli>)
add_test(NAME check-tamper COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check.sh $<TARGET_FILE:capmob_cli> ${CMAKE_SOURCE_DIR})
# the attack scripts (issue 15): ctest -L hardening runs them with the rest
set_tests_properties(output-dir check-tamper PROPERTIES LABELS hardening)
add_executable(strtod-cells strtod-cells.c)
add_test(NAME table-readers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/table-readers.sh $<TARGET_FILE:capmob_cli>
  $<TARGET_FILE:strtod-cells> ${CMAKE_SOURCE_DIR})
add_test(NAME completion COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/completion.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME figures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/figures.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME reference-data COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reference.sh $<TARGET_FILE:capmob_cli> ${CMAKE_SOURCE_DIR})

# Hardening (label "hardening"): the suite under ASan/UBSan, valgrind, fuzzing,
# an interrupted run.
add_test(NAME kill COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill.sh $<TARGET_FILE:capmob_cli>)
add_test(NAME valgrind COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/valgrind.sh $<TARGET_FILE:capmob_cli> ${CMAKE_SOURCE_DIR})
add_test(NAME fuzz COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz.sh ${CMAKE_SOURCE_DIR})
add_test(NAME sanitizers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(kill valgrind fuzz sanitizers PROPERTIES LABELS hardening)
set_tests_properties(sanitizers PROPERTIES TIMEOUT 1200)
add_test(NAME double-engine COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/double.sh $<TARGET_FILE:capmob_cli> ${CMAKE_SOURCE_DIR})
capmob_test(t-double-planar)

# Long checks, opt-in (-DCAPMOB_LONG_TESTS=ON, label "long"): issue 12's
# counterexamples run in full, millions of terms each (about two minutes).
option(CAPMOB_LONG_TESTS "build and register the long tests (label long)" OFF)
if(CAPMOB_LONG_TESTS)
  capmob_test(t-long)
  set_tests_properties(t-long PROPERTIES LABELS long TIMEOUT 1800)
endif()

# The generated tables are what the generator writes (sympy; skipped without it).
add_test(NAME regenerate-tables COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regenerate-tables.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(regenerate-tables PROPERTIES SKIP_RETURN_CODE 77)

# Installed, capmob builds and links for C and C++ consumers (pkg-config, find_package).
add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})

# The golden tables pack into a reproducible, versioned archive.
add_test(NAME pack-reference COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pack-reference.sh ${CMAKE_SOURCE_DIR})

# The Python package (python/capmob, ctypes on the shared library; unittest).
# Not in a sanitizer build: an ASan library cannot be loaded into python3.
if(NOT CAPMOB_SANITIZE)
  add_test(NAME python COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/run.sh ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_SOURCE_DIR}/python;CAPMOB_LIB=$<TARGET_FILE:capmob_shared>;CAPMOB_CLI=$<TARGET_FILE:capmob_cli>")
endif()
