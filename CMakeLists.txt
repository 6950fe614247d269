cmake_minimum_required(VERSION 3.16)
project(coach_trainee VERSION 0.1.0 LANGUAGES C CXX)

# ---------------------------------------------------------------- options
option(CT_WERROR   "Treat warnings as errors"                         OFF)
option(CT_SANITIZE "Build with AddressSanitizer + UBSan (no recover)" OFF)
option(CT_BENCH_KDL "Build the Orocos KDL comparison into the benchmark when KDL is found" ON)
option(CT_FUZZ     "Build the libFuzzer targets of tests/fuzz/ (CC=clang; scripts/fuzz)" OFF)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 14)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# ---------------------------------------------------------------- dependencies (Debian 12 packages)
find_package(mujoco REQUIRED)                # libmujoco-dev
# Debian's MuJoCo 2.2.2 config lists /usr/include/libqhull_r/ although no public header needs
# it (libqhull-dev is not a dependency): keep only the include directories that exist.
get_target_property(CT_MJ_INC mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(CT_MJ_INC_OK "")
foreach(dir ${CT_MJ_INC})
  if(EXISTS ${dir})
    list(APPEND CT_MJ_INC_OK ${dir})
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${CT_MJ_INC_OK}")
find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)   # liblapacke-dev
pkg_check_modules(CBLAS   REQUIRED IMPORTED_TARGET openblas)  # libopenblas-dev (also LAPACK)
pkg_check_modules(CJSON   REQUIRED IMPORTED_TARGET libcjson)  # libcjson-dev

# ---------------------------------------------------------------- flags
set(CT_WARN -Wall -Wextra -Wpedantic -Wshadow -Wvla)
set(CT_CWARN ${CT_WARN} -Wmissing-prototypes -Wstrict-prototypes)
if(CT_WERROR)
  list(APPEND CT_CWARN -Werror)
  list(APPEND CT_WARN -Werror)
endif()
# results must not depend on the compiler's choice to fuse multiply-adds
add_compile_options(-ffp-contract=off)
if(CT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
endif()
if(CT_FUZZ)
  # the library's C code gets libFuzzer's coverage instrumentation (docs/reliability.md)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CT_FUZZ needs clang (CC=clang): libFuzzer is clang's; scripts/fuzz sets it")
  endif()
  add_compile_options($<$<COMPILE_LANGUAGE:C>:-fsanitize=fuzzer-no-link>)
endif()

# the version string of `ct --version` and every run.json: the project version, then
# CT_VERSION_SUFFIX (e.g. -DCT_VERSION_SUFFIX=-dev); only solver/src/base/ct_version.c includes
# the generated value, so changing it recompiles that file alone
set(CT_VERSION_SUFFIX "" CACHE STRING "Appended to the project version in ct --version and run.json")
set(CT_VERSION "${PROJECT_VERSION}${CT_VERSION_SUFFIX}")
configure_file(solver/src/base/ct_version_value.h.in ${CMAKE_BINARY_DIR}/generated/ct_version_value.h @ONLY)

# ---------------------------------------------------------------- the library
# solver/src/<layer>/, lowest first: base, math, motion, kin, correct, walk and glass, exp
# (docs/architecture.md); a file includes only its own layer and the layers below it
file(GLOB CT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/src/*/*.c)
add_library(ct STATIC ${CT_SOURCES})
target_include_directories(ct PUBLIC ${CMAKE_SOURCE_DIR}/solver/include ${CMAKE_BINARY_DIR}/generated)
target_compile_options(ct PRIVATE $<$<COMPILE_LANGUAGE:C>:${CT_CWARN}>)
target_compile_definitions(ct PRIVATE CT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(ct PUBLIC mujoco::mujoco PkgConfig::LAPACKE PkgConfig::CBLAS PkgConfig::CJSON m)

# ---------------------------------------------------------------- the command line
file(GLOB CT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/cli/*.c)
add_executable(ct_cli ${CT_CLI_SOURCES})
set_target_properties(ct_cli PROPERTIES OUTPUT_NAME ct RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_options(ct_cli PRIVATE ${CT_CWARN})
target_link_libraries(ct_cli PRIVATE ct)

# ---------------------------------------------------------------- rendering (ct render, optional)
# `ct render` draws a run with MuJoCo's renderer, which needs an OpenGL context: a hidden GLFW
# window (libglfw3-dev), OpenGL (libgl-dev) and libpng (libpng-dev) for the images. Only
# solver/cli/cli_render.c and its parts solver/cli/render_*.c use them; without them (or with
# -DCT_RENDER=OFF) the parts are not compiled and `ct render` says it was built without.
# (Debian's MuJoCo config already requires OpenGL itself.)
option(CT_RENDER "Build ct render when GLFW, libpng and OpenGL are found" ON)
if(CT_RENDER)
  pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
  pkg_check_modules(PNG IMPORTED_TARGET libpng)
  find_package(OpenGL)
endif()
file(GLOB CT_RENDER_PARTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/cli/render_*.c)
if(CT_RENDER AND GLFW_FOUND AND PNG_FOUND AND OPENGL_FOUND AND TARGET OpenGL::GL)
  set_source_files_properties(${CMAKE_SOURCE_DIR}/solver/cli/cli_render.c ${CT_RENDER_PARTS}
                              PROPERTIES COMPILE_DEFINITIONS CT_HAVE_RENDER=1)
  target_link_libraries(ct_cli PRIVATE PkgConfig::GLFW PkgConfig::PNG OpenGL::GL)
  message(STATUS "ct render: enabled (GLFW ${GLFW_VERSION}, libpng ${PNG_VERSION}, OpenGL)")
else()
  set_source_files_properties(${CT_RENDER_PARTS} PROPERTIES HEADER_FILE_ONLY ON)
  message(STATUS "ct render: disabled (CT_RENDER=${CT_RENDER}; needs glfw3, libpng and OpenGL: libglfw3-dev libpng-dev libgl-dev)")
endif()

# ---------------------------------------------------------------- benchmarks (solver/bench/bench_*.c)
# one executable per solver/bench/bench_<x>.c, with its parts solver/bench/<x>_*.c (bench_step:
# step_*.c) and, when KDL is found, its KDL side solver/bench/bench_<x>_kdl.cpp
file(GLOB CT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/bench/bench_*.c)
pkg_check_modules(KDL IMPORTED_TARGET orocos-kdl)
foreach(src ${CT_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "^bench_" "" part ${name})
  file(GLOB parts CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/bench/${part}_*.c)
  set(kdl "")
  if(CT_BENCH_KDL AND KDL_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/solver/bench/${name}_kdl.cpp)
    set(kdl ${CMAKE_SOURCE_DIR}/solver/bench/${name}_kdl.cpp)
  endif()
  add_executable(${name} ${src} ${parts} ${kdl})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:C>:${CT_CWARN}>)
  target_compile_definitions(${name} PRIVATE CT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ct)
  if(kdl)
    target_compile_definitions(${name} PRIVATE CT_HAVE_KDL=1)
    target_link_libraries(${name} PRIVATE PkgConfig::KDL)
  endif()
endforeach()

# ---------------------------------------------------------------- tests: one executable per tests/test_*.c
enable_testing()
file(GLOB CT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/test_*.c)
foreach(src ${CT_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE ${CT_CWARN})
  target_compile_definitions(${name} PRIVATE CT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  target_link_libraries(${name} PRIVATE ct)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endforeach()
# the fuzz targets tests/fuzz/fuzz_<t>.c: replayed on tests/corpus/<t>/ by test_corpus (any
# compiler) and, with CT_FUZZ, libFuzzer executables fuzz_<t> (scripts/fuzz); file access of
# the config loaders goes to tests/fuzz/fuzz_files.c (docs/reliability.md)
set(CT_FUZZ_TARGETS bvh cfg sweep)
set(CT_FUZZ_WRAP -Wl,--wrap=ct_model_from_file -Wl,--wrap=ct_bvh_load)
foreach(t ${CT_FUZZ_TARGETS})
  list(APPEND CT_FUZZ_SOURCES ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_${t}.c)
endforeach()
if(TARGET test_corpus)
  target_sources(test_corpus PRIVATE ${CT_FUZZ_SOURCES} ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_files.c)
  target_compile_definitions(test_corpus PRIVATE CT_FUZZ_REPLAY=1)
  target_include_directories(test_corpus PRIVATE ${CMAKE_SOURCE_DIR}/tests/fuzz)
  target_link_options(test_corpus PRIVATE ${CT_FUZZ_WRAP})
endif()
if(CT_FUZZ)
  foreach(t ${CT_FUZZ_TARGETS})
    add_executable(fuzz_${t} ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_${t}.c ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_files.c)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    target_compile_options(fuzz_${t} PRIVATE ${CT_CWARN} -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer ${CT_FUZZ_WRAP})
    target_link_libraries(fuzz_${t} PRIVATE ct)
  endforeach()
endif()
# shell-level tests of the command line: tests/cli_*.sh
file(GLOB CT_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/cli_*.sh)
foreach(src ${CT_CLI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${src} ${CMAKE_BINARY_DIR} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()
# the table of bad inputs (tests/bad_inputs/cases.sh, one row per case; docs/reliability.md)
add_test(NAME bad_inputs COMMAND bash ${CMAKE_SOURCE_DIR}/tests/bad_inputs/run.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(bad_inputs PROPERTIES TIMEOUT 900)
