cmake_minimum_required(VERSION 3.18)
project(capmob VERSION 0.2.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# an implicit declaration is always a bug (FLINT 3's headers do not pull in
# math.h as Arb 2.23's did: pow() declared implicitly returns an int)
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Werror=implicit-function-declaration)
# GCC 12 misreads FLINT's one-element array parameters (fmpq_t, acb_t) as
# buffers of the element size and warns on every call through a struct member;
# these two warnings are false positives there.
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-stringop-overread -Wno-stringop-overflow)
endif()

# -DCAPMOB_SANITIZE=ON: AddressSanitizer and UndefinedBehaviorSanitizer, any
# report fatal (tests/sanitizers.sh builds and tests such a tree).
option(CAPMOB_SANITIZE "build with ASan and UBSan" OFF)
if(CAPMOB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- dependencies --------------------------------------------------------
# FLINT 3 carries Arb (flint/arb.h, library flint); Debian 12 ships Arb 2.23
# standalone (package libflint-arb-dev: arb.h, library flint-arb) on FLINT 2.9.
function(capmob_require var what package)
  if(NOT ${var})
    message(FATAL_ERROR "capmob needs ${what}: install the Debian package ${package} "
                        "(apt-get install ${package}), or run tools/install-deps.sh")
  endif()
endfunction()

find_path(GMP_INCLUDE_DIR gmp.h)
find_library(GMP_LIBRARY gmp)
capmob_require(GMP_LIBRARY "GMP" libgmp-dev)
capmob_require(GMP_INCLUDE_DIR "GMP headers (gmp.h)" libgmp-dev)
find_path(MPFR_INCLUDE_DIR mpfr.h)
find_library(MPFR_LIBRARY mpfr)
capmob_require(MPFR_INCLUDE_DIR "MPFR headers (mpfr.h)" libmpfr-dev)
capmob_require(MPFR_LIBRARY "MPFR" libmpfr-dev)
find_path(MPC_INCLUDE_DIR mpc.h)
find_library(MPC_LIBRARY mpc)
capmob_require(MPC_INCLUDE_DIR "MPC headers (mpc.h)" libmpc-dev)
capmob_require(MPC_LIBRARY "MPC" libmpc-dev)
find_path(FLINT_INCLUDE_DIR flint/flint.h)
find_library(FLINT_LIBRARY flint)
capmob_require(FLINT_INCLUDE_DIR "FLINT headers (flint/flint.h)" libflint-dev)
capmob_require(FLINT_LIBRARY "FLINT" libflint-dev)

# The tool's I/O: inih (scene files), json-c (manifests), nettle (SHA-256).
find_path(INIH_INCLUDE_DIR ini.h)
find_library(INIH_LIBRARY inih)
capmob_require(INIH_INCLUDE_DIR "inih headers (ini.h)" libinih-dev)
capmob_require(INIH_LIBRARY "inih" libinih-dev)
find_path(JSONC_INCLUDE_DIR json-c/json.h)
find_library(JSONC_LIBRARY json-c)
capmob_require(JSONC_INCLUDE_DIR "json-c headers (json-c/json.h)" libjson-c-dev)
capmob_require(JSONC_LIBRARY "json-c" libjson-c-dev)
find_path(NETTLE_INCLUDE_DIR nettle/sha2.h)
find_library(NETTLE_LIBRARY nettle)
capmob_require(NETTLE_INCLUDE_DIR "nettle headers (nettle/sha2.h)" nettle-dev)
capmob_require(NETTLE_LIBRARY "nettle" nettle-dev)
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)

# the revision, for the manifests
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE CAPMOB_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CAPMOB_GIT_REVISION)
  set(CAPMOB_GIT_REVISION "unknown")
endif()

set(ARB_LIBRARIES "")
set(CAPMOB_FLINT3 0)
if(EXISTS "${FLINT_INCLUDE_DIR}/flint/arb.h")
  # FLINT 3: Arb is part of libflint; its headers live in flint/.
  set(CAPMOB_FLINT3 1)
  set(ARB_INCLUDE_DIR "${FLINT_INCLUDE_DIR}/flint")
  message(STATUS "capmob: using FLINT 3 (Arb inside libflint)")
else()
  find_path(ARB_INCLUDE_DIR arb.h)
  find_library(ARB_LIBRARY NAMES flint-arb arb)
  capmob_require(ARB_INCLUDE_DIR "Arb headers (arb.h)" libflint-arb-dev)
  capmob_require(ARB_LIBRARY "Arb" libflint-arb-dev)
  set(ARB_LIBRARIES ${ARB_LIBRARY})
  message(STATUS "capmob: using standalone Arb ${ARB_LIBRARY} with FLINT 2")
endif()

# --- library and tool ----------------------------------------------------
# One folder per module (docs/architecture.md); dependencies point one way:
# cli -> io -> library;  text -> eval -> series -> modes -> core;  eval -> planar -> core;
# double -> series (tables) -> core;  mpfr -> core.
set(CAPMOB_CORE   src/core/point.c src/core/tol.c src/core/physical.c src/core/parse_number.c
                  src/core/format.c src/core/version.c)
set(CAPMOB_MODES  src/modes/mode_solve.c src/modes/lamb.c src/modes/pair.c src/modes/displacement.c)
set(CAPMOB_SERIES src/series/tables.c src/series/table_poly.c src/series/self_term.c src/series/exact.c src/series/term.c
                  src/series/tail.c src/series/sum.c src/series/fraction.c)
set(CAPMOB_PLANAR src/planar/planar.c)
set(CAPMOB_TIME   src/time/poly.c src/time/mode.c src/time/tail.c src/time/em.c src/time/planar.c src/time/eval.c)
set(CAPMOB_EVAL   src/eval/eval.c src/eval/peaks.c src/eval/term_count.c)
set(CAPMOB_MPFR   src/mpfr/engine.c)
set(CAPMOB_DOUBLE src/double/engine.c src/double/em.c src/double/planar_tail.c
                  src/double/expint.c)
set(CAPMOB_TEXT   src/text/args.c src/text/inputs.c src/text/row.c src/text/table.c src/text/api.c)
# capmob_config.h: the version and the FLINT shape, for capmob.h
configure_file(include/capmob_config.h.in ${CMAKE_BINARY_DIR}/include/capmob_config.h @ONLY)

# The library's objects once (position independent), as a static library
# (the tool and the tests, which also call internal functions) and a shared
# one (installed as libcapmob.so beside libcapmob.a).
add_library(capmob_objects OBJECT ${CAPMOB_CORE} ${CAPMOB_MODES} ${CAPMOB_SERIES} ${CAPMOB_PLANAR} ${CAPMOB_TIME}
            ${CAPMOB_EVAL} ${CAPMOB_MPFR} ${CAPMOB_DOUBLE} ${CAPMOB_TEXT})
set_target_properties(capmob_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
# the closed-form tail's complex products and transforms see finite values only
# (its result is checked with isfinite): no C99 Annex G inf/nan recovery
set_source_files_properties(src/double/planar_tail.c PROPERTIES COMPILE_OPTIONS "-fcx-limited-range;-frounding-math")
# the double engine runs again rounded up and down (its estimate, engine.c):
# no constant folding that assumes round-to-nearest
set_source_files_properties(src/double/engine.c src/double/em.c src/double/expint.c PROPERTIES COMPILE_OPTIONS "-frounding-math")
# In the build tree Arb's own directory is on the path (the sources include
# "arb.h", "acb_poly.h", ...); installed, capmob.h finds Arb through
# capmob_config.h and needs only FLINT's top directory.
set(CAPMOB_PUBLIC_INCLUDES $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include> $<BUILD_INTERFACE:${ARB_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:include> ${FLINT_INCLUDE_DIR} ${MPC_INCLUDE_DIR} ${MPFR_INCLUDE_DIR} ${GMP_INCLUDE_DIR})
# Threads: the library makes its constant tables once under pthread_once
# (core/version.c, double/expint.c) and keeps per-thread state (__thread)
set(CAPMOB_PUBLIC_LIBS ${ARB_LIBRARIES} ${FLINT_LIBRARY} ${MPC_LIBRARY} ${MPFR_LIBRARY} ${GMP_LIBRARY}
    quadmath m Threads::Threads)
target_include_directories(capmob_objects PUBLIC ${CAPMOB_PUBLIC_INCLUDES} PRIVATE src)
add_library(capmob STATIC $<TARGET_OBJECTS:capmob_objects>)
add_library(capmob_shared SHARED $<TARGET_OBJECTS:capmob_objects>)
foreach(t capmob capmob_shared)
  target_include_directories(${t} PUBLIC ${CAPMOB_PUBLIC_INCLUDES})
  target_link_libraries(${t} PUBLIC ${CAPMOB_PUBLIC_LIBS})
endforeach()
set_target_properties(capmob PROPERTIES EXPORT_NAME capmob_static)
# installed, the shared library and the tool keep a run path to dependencies
# outside the system's directories (FLINT 3 from a private prefix)
set_target_properties(capmob_shared PROPERTIES OUTPUT_NAME capmob EXPORT_NAME capmob
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                      INSTALL_RPATH_USE_LINK_PATH TRUE)

# the figure style (tools/figure-style.gp), built into the tool as one C
# string so capmob's plots and tools/figures.sh look alike
set(IN ${CMAKE_SOURCE_DIR}/tools/figure-style.gp)
set(OUT ${CMAKE_BINARY_DIR}/include/style.h)
include(cmake/embed-style.cmake)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS tools/figure-style.gp)

set(CAPMOB_IO  src/io/alloc.c src/io/ball.c src/io/manifest.c src/io/csv.c src/io/scene.c src/io/output.c)
set(CAPMOB_CLI src/cli/main.c src/cli/args.c src/cli/eval.c src/cli/sweep.c src/cli/bench.c src/cli/bench_near.c src/cli/terms.c
               src/cli/peaks.c src/cli/verify.c src/cli/run.c src/cli/merge.c src/cli/pool.c src/cli/check.c src/cli/stability.c
               src/cli/planar_study.c src/cli/planar_time.c src/cli/report.c)
add_executable(capmob_cli ${CAPMOB_IO} ${CAPMOB_CLI})
set_target_properties(capmob_cli PROPERTIES OUTPUT_NAME capmob INSTALL_RPATH_USE_LINK_PATH TRUE)
target_include_directories(capmob_cli PRIVATE src ${CMAKE_BINARY_DIR}/include ${INIH_INCLUDE_DIR} ${JSONC_INCLUDE_DIR} ${NETTLE_INCLUDE_DIR})
target_compile_definitions(capmob_cli PRIVATE CAPMOB_GIT_REVISION="${CAPMOB_GIT_REVISION}")
target_link_libraries(capmob_cli capmob ${INIH_LIBRARY} ${JSONC_LIBRARY} ${NETTLE_LIBRARY} Threads::Threads)

# --- install: like Arb and GSL --------------------------------------------
# libcapmob.so and .a, capmob.h and capmob_config.h, the capmob tool, capmob.pc
# (pkg-config) and capmobConfig.cmake (find_package(capmob), target
# capmob::capmob, and capmob::capmob_static), the docs, scenes and golden
# tables under share/capmob.  tests/install.sh builds a consumer both ways.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS capmob capmob_shared EXPORT capmobTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS capmob_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES include/capmob.h ${CMAKE_BINARY_DIR}/include/capmob_config.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY docs scenes reference_data DESTINATION ${CMAKE_INSTALL_DATADIR}/capmob)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/capmob)
# bash completion, and a man page made from --help by help2man (a build
# dependency of tools/install-deps.sh; without it, no man page and a note)
install(FILES tools/completion/capmob.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME capmob)
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/capmob.1
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --version-string=${PROJECT_VERSION}
            --name "certified hydrodynamic mobility near a spherical elastic capsule"
            -o ${CMAKE_BINARY_DIR}/capmob.1 $<TARGET_FILE:capmob_cli>
    DEPENDS capmob_cli VERBATIM)
  add_custom_target(capmob_man ALL DEPENDS ${CMAKE_BINARY_DIR}/capmob.1)
  install(FILES ${CMAKE_BINARY_DIR}/capmob.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (tools/install-deps.sh --build installs it)")
endif()
# the Python package, for PYTHONPATH=<prefix>/share/capmob/python (or pip install ./python)
install(DIRECTORY python/capmob DESTINATION ${CMAKE_INSTALL_DATADIR}/capmob/python
        PATTERN __pycache__ EXCLUDE)
install(EXPORT capmobTargets NAMESPACE capmob:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/capmob)
configure_package_config_file(cmake/capmobConfig.cmake.in ${CMAKE_BINARY_DIR}/capmobConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/capmob)
# 0.x: a minor version may change the API
write_basic_package_version_file(${CMAKE_BINARY_DIR}/capmobConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/capmobConfig.cmake ${CMAKE_BINARY_DIR}/capmobConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/capmob)
# pkg-config: the dependencies as link flags (Debian's FLINT 2.9 and Arb ship
# no .pc files); FLINT's include directory only when it is not a system one
set(CAPMOB_PC_CFLAGS "")
if(NOT FLINT_INCLUDE_DIR STREQUAL "/usr/include")
  set(CAPMOB_PC_CFLAGS "-I${FLINT_INCLUDE_DIR}")
endif()
set(CAPMOB_PC_LIBS "")
foreach(lib ${ARB_LIBRARIES} ${FLINT_LIBRARY} ${MPC_LIBRARY} ${MPFR_LIBRARY} ${GMP_LIBRARY})
  get_filename_component(dir ${lib} DIRECTORY)
  get_filename_component(name ${lib} NAME_WE)
  string(REGEX REPLACE "^lib" "" name ${name})
  if(NOT dir MATCHES "^/usr/lib" AND NOT dir MATCHES "^/lib")
    string(APPEND CAPMOB_PC_LIBS " -L${dir} -Wl,-rpath,${dir}")
  endif()
  string(APPEND CAPMOB_PC_LIBS " -l${name}")
endforeach()
file(RELATIVE_PATH CAPMOB_PC_RELPREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(cmake/capmob.pc.in ${CMAKE_BINARY_DIR}/capmob.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/capmob.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# --- tests -----------------------------------------------------------------
enable_testing()
add_subdirectory(tests)
