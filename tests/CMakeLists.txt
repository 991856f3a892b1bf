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
capmob_test(t-io)
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh $<TARGET_FILE:capmob_cli>)
capmob_test(t-pair)
capmob_test(t-deformation)
capmob_test(t-planar)
