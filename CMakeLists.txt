cmake_minimum_required(VERSION 3.18)
project(headneck VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(HN_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(HN_FUZZ "Build the readers' libFuzzer harnesses (clang; scripts/fuzz.sh)" OFF)
# Warnings are on for everyone; they fail the build only where the project
# gates itself (scripts/test.sh turns HN_WERROR on). A user's compiler or
# build type may warn where the project's own does not, and should not stop
# the build.
option(HN_WERROR "Treat compiler warnings as errors (the project's own gate)" OFF)
set(HN_WARNINGS -Wall -Wextra)
if(HN_WERROR)
  list(APPEND HN_WARNINGS -Werror)
endif()
if(HN_SANITIZE)
  # The warnings gate is the normal build: GCC's sanitizer instrumentation
  # makes -Wformat-overflow, -Warray-bounds and -Wstringop-* report paths
  # that cannot be taken (GCC manual, -fsanitize=address), so a sanitizer
  # build warns but does not fail on them (HN_WERROR does not apply).
  set(HN_WARNINGS -Wall -Wextra)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HN_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HN_FUZZ needs clang: cmake -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # coverage for libFuzzer in every object; the harnesses link libFuzzer itself
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# Every public header installs into one folder, include/headneck/: consumers
# write #include "headneck.h", "headneck_plugin.h", "headneck_simbody.h".
set(HN_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/headneck)

find_package(Simbody REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-png)
pkg_check_modules(PANGO REQUIRED IMPORTED_TARGET pangocairo)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

# The library: every C and C++ file in src/'s layers (src/README.md), one
# file per concern. Headers are included with their folder ("model/sim.h").
set(HN_LAYERS base numerics io model assess studies)
set(HN_LIB_GLOBS)
foreach(layer ${HN_LAYERS})
  list(APPEND HN_LIB_GLOBS src/${layer}/*.c src/${layer}/*.cpp)
endforeach()
file(GLOB HN_LIB_SOURCES CONFIGURE_DEPENDS ${HN_LIB_GLOBS})
# SUNDIALS is linked statically and kept inside: Simbody's SimTKmath exports
# the N_Vector functions of the SUNDIALS 2 it embeds under the same names, so
# a host that links Simbody ahead of us (a Simbody full-body model with the
# neck attached, plugin/hosts/simbody) would otherwise hand our CVODE
# Simbody's vectors. "--exclude-libs,ALL" keeps the archives' symbols out of
# every library and program that links them.
# SUNDIALS comes first on the link line, so that its symbols resolve from its
# archive before the linker meets SimTKmath's.
set(HN_LIB_DEPS SUNDIALS::cvode_static ${Simbody_LIBRARIES} PkgConfig::YAML PkgConfig::NLOPT
  Threads::Threads m)
# The library's objects, compiled once with hidden visibility: only what
# src/headneck.h declares (HN_API) is exported from the shared library.
add_library(headneck_objects OBJECT ${HN_LIB_SOURCES})
# CVODE's arithmetic compiled here gives SUNDIALS' bits only if no product
# and sum is fused (a build for a CPU with FMA would contract them). Its
# element-wise loops over the 16 (21) states are vectorised: the same
# operations two at a time, so the same bits (GCC keeps sums in order), and
# a case 3-4 % faster (docs/speed.md, seventh round).
set_source_files_properties(src/model/ode_vector.c PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-ftree-vectorize")
set_target_properties(headneck_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(headneck_objects PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_include_directories(headneck_objects SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(headneck_objects PRIVATE ${HN_LIB_DEPS})
target_compile_options(headneck_objects PRIVATE ${HN_WARNINGS})
target_compile_definitions(headneck_objects PRIVATE HN_VERSION="${PROJECT_VERSION}")
# libheadneck.so: the public C API and nothing else (tests/test_abi.c checks
# its exported symbols against the header).
# A version script also keeps out the C++ standard library's template
# instantiations, which libstdc++'s headers give default visibility.
file(WRITE ${CMAKE_BINARY_DIR}/headneck.map "{ global: hn_*; local: *; };\n")
add_library(headneck SHARED $<TARGET_OBJECTS:headneck_objects>)
target_include_directories(headneck PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${HN_INSTALL_INCLUDEDIR}>)
# The SONAME carries the version up to the part that may break the ABI:
# MAJOR.MINOR before 1.0 (libheadneck.so.0.2), MAJOR from 1.0. A public
# function renamed or removed, or a public struct or enum changed, is an ABI
# break: it bumps the minor version before 1.0 (the major after), and with it
# the SONAME, so that programs linked against the old names keep loading the
# old library (the two install side by side) instead of failing on an
# undefined symbol (renaming the force-law helpers hn_neck_* to hn_force_*
# is such a break).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(HN_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(HN_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(headneck PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${HN_SOVERSION})
target_link_libraries(headneck PRIVATE ${HN_LIB_DEPS})
target_link_options(headneck PRIVATE "LINKER:--exclude-libs,ALL"
  "LINKER:--version-script=${CMAKE_BINARY_DIR}/headneck.map")
set_target_properties(headneck PROPERTIES LINK_DEPENDS ${CMAKE_BINARY_DIR}/headneck.map)
# The same objects as a static library for the project's own programs, which
# use the layers' internal headers too (the CLI, reports, plugin, hosts,
# benchmarks and tests).
add_library(headneck_internal STATIC $<TARGET_OBJECTS:headneck_objects>)
target_include_directories(headneck_internal PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(headneck_internal PUBLIC ${HN_LIB_DEPS})
# Only SUNDIALS' archive: excluding all archives would also hide the exports
# of a static sanitizer runtime (clang's libclang_rt.asan.a in the fuzzing
# build), whose allocator the shared libraries must share.
target_link_options(headneck_internal INTERFACE "LINKER:--exclude-libs,libsundials_cvode.a")

# The reporting module (Cairo + Pango), kept apart from the physics.
file(GLOB HN_REPORT_SOURCES CONFIGURE_DEPENDS reports/*.c)
if(HN_REPORT_SOURCES)
  add_library(headneck_reports STATIC ${HN_REPORT_SOURCES})
  target_include_directories(headneck_reports PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(headneck_reports PUBLIC headneck_internal PkgConfig::CAIRO PkgConfig::PANGO m)
  target_compile_options(headneck_reports PRIVATE ${HN_WARNINGS})
  target_compile_definitions(headneck_reports PRIVATE HN_VERSION="${PROJECT_VERSION}")
  set(HN_REPORTS_LIB headneck_reports)
endif()

# The command-line program.
file(GLOB HN_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.c)
add_executable(headneck_cli ${HN_CLI_SOURCES})
set_target_properties(headneck_cli PROPERTIES OUTPUT_NAME headneck)
target_link_libraries(headneck_cli PRIVATE headneck_internal ${HN_REPORTS_LIB} m)
target_compile_options(headneck_cli PRIVATE ${HN_WARNINGS})
target_compile_definitions(headneck_cli PRIVATE HN_VERSION="${PROJECT_VERSION}")

# The embeddable plugin.
file(GLOB HN_PLUGIN_SOURCES CONFIGURE_DEPENDS plugin/*.c)
if(HN_PLUGIN_SOURCES)
  add_library(headneck_plugin SHARED ${HN_PLUGIN_SOURCES})
  # Its header is plugin/headneck_plugin.h; only the hnp_ functions are exported.
  target_include_directories(headneck_plugin PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${HN_INSTALL_INCLUDEDIR}>)
  # Its SONAME is its ABI's version, HNP_ABI_VERSION of the header, which
  # changes whenever a function, a struct's layout or a meaning changes
  # (libheadneck_plugin.so.3): the library's version moves without it.
  file(STRINGS ${CMAKE_SOURCE_DIR}/plugin/headneck_plugin.h HN_PLUGIN_ABI
    REGEX "^#define HNP_ABI_VERSION [0-9]+$")
  string(REGEX REPLACE "^#define HNP_ABI_VERSION " "" HN_PLUGIN_ABI "${HN_PLUGIN_ABI}")
  if(NOT HN_PLUGIN_ABI MATCHES "^[0-9]+$")
    message(FATAL_ERROR "plugin/headneck_plugin.h: no '#define HNP_ABI_VERSION N' line")
  endif()
  set_target_properties(headneck_plugin PROPERTIES VERSION ${HN_PLUGIN_ABI} SOVERSION ${HN_PLUGIN_ABI})
  # The library's code is linked in; a version script keeps its hn_ functions
  # (and libstdc++'s template instantiations) out of the plugin's exports.
  set_target_properties(headneck_plugin PROPERTIES C_VISIBILITY_PRESET hidden)
  target_link_libraries(headneck_plugin PRIVATE headneck_internal m)
  file(WRITE ${CMAKE_BINARY_DIR}/headneck_plugin.map "{ global: hnp_*; local: *; };\n")
  target_link_options(headneck_plugin PRIVATE
    "LINKER:--version-script=${CMAKE_BINARY_DIR}/headneck_plugin.map")
  target_compile_options(headneck_plugin PRIVATE ${HN_WARNINGS})
  target_link_libraries(headneck_cli PRIVATE headneck_plugin) # headneck cosim

  # The Simbody host (plugin/hosts/simbody): the neck attached to a Simbody
  # system (plugin/headneck_simbody.h) beside the same host through the C ABI.
  add_executable(headneck_simbody_host plugin/hosts/simbody/simbody_host.cpp)
  target_include_directories(headneck_simbody_host PRIVATE ${CMAKE_SOURCE_DIR})
  target_include_directories(headneck_simbody_host SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  target_link_libraries(headneck_simbody_host PRIVATE headneck_plugin headneck_internal
    ${Simbody_LIBRARIES})
  target_compile_options(headneck_simbody_host PRIVATE ${HN_WARNINGS})
endif()

# Benchmarks: built, never run by the tests.
file(GLOB HN_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.c)
list(FILTER HN_BENCH_SOURCES EXCLUDE REGEX "/bench/bench_seat\\.c$") # with MuJoCo, below
foreach(src ${HN_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE headneck_internal m)
  target_compile_options(${name} PRIVATE ${HN_WARNINGS})
endforeach()
if(TARGET bench_plugin)
  target_link_libraries(bench_plugin PRIVATE headneck_plugin)
endif()

# Tests: every tests/test_*.c is one cmocka program, run by ctest from the
# source tree. HN_CLI names the built command-line program for CLI tests.
enable_testing()
# The sources keep the project's .clang-format (scripts/format.sh applies it).
find_program(HN_CLANG_FORMAT clang-format)
if(HN_CLANG_FORMAT)
  add_test(NAME format COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/format.sh --check)
endif()

# Helpers shared by the test programs, built once.
add_library(hn_testsupport STATIC tests/testutil.c tests/testimage.c)
target_include_directories(hn_testsupport PUBLIC ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/src
  ${CMAKE_SOURCE_DIR})
target_link_libraries(hn_testsupport PUBLIC headneck_internal ${HN_REPORTS_LIB} PkgConfig::CMOCKA m)
target_compile_options(hn_testsupport PRIVATE ${HN_WARNINGS})
file(GLOB HN_TEST_SOURCES CONFIGURE_DEPENDS tests/test_*.c)
# These have their own blocks at the end (other dependencies, other targets).
list(FILTER HN_TEST_SOURCES EXCLUDE REGEX "/tests/test_(mujoco_host|seat_host|seat_cli|fmi2|fmu_neck|abi)\\.c$")
# The readers' fuzz harnesses (tests/fuzz/): replayed over the committed
# corpus by test_fuzz_corpus, and libFuzzer programs with -DHN_FUZZ=ON.
add_library(hn_fuzz_harnesses STATIC tests/fuzz/fuzz_readers.c tests/fuzz/fuzz_common.c)
target_include_directories(hn_fuzz_harnesses PUBLIC ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(hn_fuzz_harnesses PUBLIC headneck_internal)
target_compile_options(hn_fuzz_harnesses PRIVATE ${HN_WARNINGS})
if(HN_FUZZ)
  foreach(reader model loadcase input corridor table lsdyna digitised isomme seat pulse)
    add_executable(fuzz_${reader} tests/fuzz/fuzz_main.c)
    target_compile_definitions(fuzz_${reader} PRIVATE HN_FUZZ_TARGET=hn_fuzz_${reader})
    target_link_libraries(fuzz_${reader} PRIVATE hn_fuzz_harnesses)
    target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
    # the library holds C++ (Simbody): link with the C++ driver, for UBSan's C++ runtime
    set_target_properties(fuzz_${reader} PROPERTIES LINKER_LANGUAGE CXX)
  endforeach()
endif()

foreach(src ${HN_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hn_testsupport)
  if(name STREQUAL "test_fuzz_corpus")
    target_link_libraries(${name} PRIVATE hn_fuzz_harnesses)
  endif()
  target_compile_options(${name} PRIVATE ${HN_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    HN_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HN_CLI="$<TARGET_FILE:headneck_cli>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=STDOUT")
  add_dependencies(${name} headneck_cli)
endforeach()
# The benchmarks' arguments (their figures are never checked).
if(TARGET test_bench_args)
  target_compile_definitions(test_bench_args PRIVATE HN_BENCH_DIR="${CMAKE_BINARY_DIR}")
  foreach(b bench_speed bench_load bench_plugin bench_simulate bench_study bench_sweep
            bench_limits bench_loads)
    add_dependencies(test_bench_args ${b})
  endforeach()
endif()
# The option parser's test calls it directly (it is the program's, not the library's).
if(TARGET test_cli_options)
  target_sources(test_cli_options PRIVATE src/cli/options.c src/cli/options_help.c)
endif()
# The plugin's tests drive its C ABI.
if(TARGET test_plugin)
  target_link_libraries(test_plugin PRIVATE headneck_plugin Threads::Threads)
endif()
if(TARGET test_plugin_contact)
  target_link_libraries(test_plugin_contact PRIVATE headneck_plugin)
endif()
if(TARGET test_plugin_stepping)
  target_link_libraries(test_plugin_stepping PRIVATE headneck_plugin)
endif()
if(TARGET test_control)
  target_link_libraries(test_control PRIVATE headneck_plugin)
endif()
if(TARGET test_simbody_host)
  target_compile_definitions(test_simbody_host PRIVATE
    HN_SIMBODY_HOST="$<TARGET_FILE:headneck_simbody_host>")
  add_dependencies(test_simbody_host headneck_simbody_host)
endif()

# The MuJoCo host (plugin/hosts/mujoco/): MuJoCo's humanoid on a sled,
# carrying the neck through a callback (docs/model.md §14). Built only where MuJoCo is
# installed (Debian: libmujoco-dev; the humanoid model is in libmujoco-samples).
# Debian's package ships a CMake config that also requires OpenGL, which this
# headless host does not use, so header and library are looked up directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  message(STATUS "MuJoCo: ${MUJOCO_LIBRARY}; building the MuJoCo host")
  set(HN_MJHOST_SLED_XML "${CMAKE_SOURCE_DIR}/plugin/hosts/mujoco/sled.xml")
  add_library(hn_mujoco_host STATIC plugin/hosts/mujoco/mujoco_host.c)
  target_include_directories(hn_mujoco_host PUBLIC ${CMAKE_SOURCE_DIR}/plugin/hosts/mujoco
    ${CMAKE_SOURCE_DIR})
  target_include_directories(hn_mujoco_host SYSTEM PUBLIC ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(hn_mujoco_host PUBLIC ${MUJOCO_LIBRARY} Threads::Threads m)
  target_compile_options(hn_mujoco_host PRIVATE ${HN_WARNINGS})

  add_executable(headneck_mujoco_host plugin/hosts/mujoco/mujoco_host_main.c)
  target_link_libraries(headneck_mujoco_host PRIVATE hn_mujoco_host headneck_plugin headneck_internal)
  target_compile_options(headneck_mujoco_host PRIVATE ${HN_WARNINGS})
  target_compile_definitions(headneck_mujoco_host PRIVATE HN_MJHOST_SLED_XML="${HN_MJHOST_SLED_XML}"
    HN_MJHOST_MODEL="${CMAKE_SOURCE_DIR}/models/female35_active.yaml")

  add_executable(test_mujoco_host tests/test_mujoco_host.c)
  target_link_libraries(test_mujoco_host PRIVATE hn_mujoco_host hn_testsupport)
  target_compile_options(test_mujoco_host PRIVATE ${HN_WARNINGS})
  target_compile_definitions(test_mujoco_host PRIVATE HN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HN_MJHOST_SLED_XML="${HN_MJHOST_SLED_XML}"
    HN_MJHOST_CLI="$<TARGET_FILE:headneck_mujoco_host>")
  add_dependencies(test_mujoco_host headneck_mujoco_host)
  add_test(NAME test_mujoco_host COMMAND test_mujoco_host)
  set_tests_properties(test_mujoco_host PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=STDOUT")
  # The seat-test host (plugin/hosts/mujoco/seat_host.c, docs/model.md §19): a
  # seated body (models/hosts/) in a seat (models/seats/) on the sled.
  add_library(hn_seat_host STATIC plugin/hosts/mujoco/seat_host.c)
  target_link_libraries(hn_seat_host PUBLIC hn_mujoco_host headneck_internal)
  target_compile_options(hn_seat_host PRIVATE ${HN_WARNINGS})
  # One seat test as a library call (seat_run.h): the host program, the
  # `headneck seat-test` and `seat-study` commands and the benchmark share it.
  add_library(hn_seat_run STATIC plugin/hosts/mujoco/seat_run.c)
  target_link_libraries(hn_seat_run PUBLIC hn_seat_host headneck_plugin headneck_internal)
  target_compile_options(hn_seat_run PRIVATE ${HN_WARNINGS})
  add_executable(headneck_seat_host plugin/hosts/mujoco/seat_host_main.c)
  target_link_libraries(headneck_seat_host PRIVATE hn_seat_run)
  target_compile_options(headneck_seat_host PRIVATE ${HN_WARNINGS})
  # `headneck seat-test` runs the seat test in MuJoCo: the command-line
  # program links the seat-test library where MuJoCo is found (cli is the
  # top layer, above plugin/); elsewhere the command says it was not built.
  target_link_libraries(headneck_cli PRIVATE hn_seat_run)
  target_compile_definitions(headneck_cli PRIVATE HN_HAVE_SEAT_TEST)
  add_executable(test_seat_host tests/test_seat_host.c)
  target_link_libraries(test_seat_host PRIVATE hn_seat_run hn_seat_host headneck_plugin hn_testsupport)
  target_compile_options(test_seat_host PRIVATE ${HN_WARNINGS})
  target_compile_definitions(test_seat_host PRIVATE HN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HN_SEAT_HOST_CLI="$<TARGET_FILE:headneck_seat_host>")
  add_dependencies(test_seat_host headneck_seat_host)
  add_test(NAME test_seat_host COMMAND test_seat_host)
  add_executable(bench_seat bench/bench_seat.c)
  target_link_libraries(bench_seat PRIVATE hn_seat_run m)
  target_compile_options(bench_seat PRIVATE ${HN_WARNINGS})
  add_dependencies(test_bench_args bench_seat)
  add_executable(test_seat_cli tests/test_seat_cli.c)
  target_link_libraries(test_seat_cli PRIVATE hn_testsupport)
  target_compile_options(test_seat_cli PRIVATE ${HN_WARNINGS})
  target_compile_definitions(test_seat_cli PRIVATE HN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HN_CLI="$<TARGET_FILE:headneck_cli>" HN_SEAT_HOST_CLI="$<TARGET_FILE:headneck_seat_host>")
  add_dependencies(test_seat_cli headneck_cli headneck_seat_host)
  add_test(NAME test_seat_cli COMMAND test_seat_cli)
  set_tests_properties(test_seat_cli PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=STDOUT")
  set_tests_properties(test_seat_host PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=STDOUT")
else()
  message(STATUS "MuJoCo not found (Debian: libmujoco-dev): the MuJoCo host and its test are not built")
endif()

# FMI 2.0 groundwork (plugin/fmi2/): a dummy Co-Simulation FMU (tests/fmu_dummy,
# y' = u - y), staged in build/dummy_fmu/ and zipped into build/dummy.fmu, and
# the test master that unzips and drives it (tests/fmi2_master.c).
set(HN_DUMMY_FMU_GUID "{5f1c2a8e-7d43-4b9a-a0e6-3c8d91b27f45}")
set(HN_DUMMY_FMU_STAGE ${CMAKE_BINARY_DIR}/dummy_fmu)
add_library(dummy_fmu SHARED tests/fmu_dummy/dummy_fmu.c)
set_target_properties(dummy_fmu PROPERTIES OUTPUT_NAME dummy PREFIX "" C_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${HN_DUMMY_FMU_STAGE}/binaries/linux64)
target_include_directories(dummy_fmu PRIVATE ${CMAKE_SOURCE_DIR}/plugin/fmi2)
target_compile_definitions(dummy_fmu PRIVATE HN_FMI2_BUILDING_FMU DUMMY_GUID="${HN_DUMMY_FMU_GUID}")
target_link_libraries(dummy_fmu PRIVATE m)
target_compile_options(dummy_fmu PRIVATE ${HN_WARNINGS})
configure_file(tests/fmu_dummy/modelDescription.xml.in ${HN_DUMMY_FMU_STAGE}/modelDescription.xml @ONLY)
configure_file(tests/fmu_dummy/resources/dummy.txt ${HN_DUMMY_FMU_STAGE}/resources/dummy.txt COPYONLY)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/dummy.fmu
  COMMAND ${CMAKE_COMMAND} -E tar cf ${CMAKE_BINARY_DIR}/dummy.fmu --format=zip
          modelDescription.xml binaries resources
  WORKING_DIRECTORY ${HN_DUMMY_FMU_STAGE}
  DEPENDS dummy_fmu $<TARGET_FILE:dummy_fmu> ${HN_DUMMY_FMU_STAGE}/modelDescription.xml
          ${HN_DUMMY_FMU_STAGE}/resources/dummy.txt
  COMMENT "Zipping the dummy FMU into dummy.fmu")
add_custom_target(dummy_fmu_archive ALL DEPENDS ${CMAKE_BINARY_DIR}/dummy.fmu)

add_executable(test_fmi2 tests/test_fmi2.c tests/fmi2_master.c)
target_include_directories(test_fmi2 PRIVATE ${CMAKE_SOURCE_DIR}/plugin/fmi2)
target_link_libraries(test_fmi2 PRIVATE hn_testsupport ${CMAKE_DL_LIBS} m)
target_compile_options(test_fmi2 PRIVATE ${HN_WARNINGS})
target_compile_definitions(test_fmi2 PRIVATE HN_DUMMY_FMU="${CMAKE_BINARY_DIR}/dummy.fmu"
  HN_DUMMY_FMU_GUID="${HN_DUMMY_FMU_GUID}" HN_CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(test_fmi2 dummy_fmu_archive)
add_test(NAME test_fmi2 COMMAND test_fmi2)
set_tests_properties(test_fmi2 PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=STDOUT")

# The neck as an FMI 2.0 Co-Simulation FMU (plugin/fmi2/headneck_fmu.c on the C
# ABI): `cmake --build build --target fmu` stages build/headneck_fmu/ and zips it
# into build/headneck_female35.fmu: modelDescription.xml (generated from
# plugin/fmi2/fmu_variables.h), binaries/linux64/headneck_female35.so (the
# model's code linked in, exporting only the fmi2 functions), resources/models/
# (the model file, its default load case and input). Simbody, libyaml and NLopt
# stay the system's (Debian packages).
# A new guid whenever the variables change (names, references, limits).
set(HN_FMU_GUID "{82be1c91-e96b-4aa2-9d6b-d74a77e6ffe3}")
set(HN_FMU_STAGE ${CMAKE_BINARY_DIR}/headneck_fmu)
set(HN_FMU ${CMAKE_BINARY_DIR}/headneck_female35.fmu)
add_executable(fmu_model_description plugin/fmi2/fmu_model_description.c)
target_include_directories(fmu_model_description PRIVATE ${CMAKE_SOURCE_DIR}/plugin/fmi2
  ${CMAKE_SOURCE_DIR})
target_link_libraries(fmu_model_description PRIVATE headneck_internal)
target_compile_options(fmu_model_description PRIVATE ${HN_WARNINGS})
add_library(headneck_fmu SHARED plugin/fmi2/headneck_fmu.c plugin/headneck_plugin.c)
set_target_properties(headneck_fmu PROPERTIES OUTPUT_NAME headneck_female35 PREFIX ""
  C_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${HN_FMU_STAGE}/binaries/linux64)
target_include_directories(headneck_fmu PRIVATE ${CMAKE_SOURCE_DIR}/plugin/fmi2 ${CMAKE_SOURCE_DIR})
target_compile_definitions(headneck_fmu PRIVATE HN_FMI2_BUILDING_FMU HN_FMU_GUID="${HN_FMU_GUID}")
target_link_libraries(headneck_fmu PRIVATE headneck_internal m)
# it exports the FMI 2.0 functions only (the C ABI inside it stays internal)
file(WRITE ${CMAKE_BINARY_DIR}/headneck_fmu.map "{ global: fmi2*; local: *; };\n")
target_link_options(headneck_fmu PRIVATE "LINKER:--version-script=${CMAKE_BINARY_DIR}/headneck_fmu.map")
target_compile_options(headneck_fmu PRIVATE ${HN_WARNINGS})
set(HN_FMU_RESOURCES models/female35.yaml models/female35_perlevel.yaml
  models/female35_passive_perlevel.yaml models/female35_passive_calibrated.yaml
  models/female35_active.yaml models/male50.yaml
  models/loadcases/jari_synthetic.yaml
  models/inputs/jari_synthetic_t1.csv)
set(HN_FMU_STAGED ${HN_FMU_STAGE}/modelDescription.xml)
add_custom_command(OUTPUT ${HN_FMU_STAGE}/modelDescription.xml
  COMMAND fmu_model_description ${HN_FMU_STAGE}/modelDescription.xml "${HN_FMU_GUID}" headneck_female35
  DEPENDS fmu_model_description plugin/fmi2/fmu_variables.h
  COMMENT "Writing the FMU's modelDescription.xml")
foreach(res ${HN_FMU_RESOURCES})
  add_custom_command(OUTPUT ${HN_FMU_STAGE}/resources/${res}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/${res} ${HN_FMU_STAGE}/resources/${res}
    DEPENDS ${CMAKE_SOURCE_DIR}/${res})
  list(APPEND HN_FMU_STAGED ${HN_FMU_STAGE}/resources/${res})
endforeach()
add_custom_command(OUTPUT ${HN_FMU}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${HN_FMU}
  COMMAND ${CMAKE_COMMAND} -E tar cf ${HN_FMU} --format=zip modelDescription.xml binaries resources
  WORKING_DIRECTORY ${HN_FMU_STAGE}
  DEPENDS headneck_fmu $<TARGET_FILE:headneck_fmu> ${HN_FMU_STAGED}
  COMMENT "Zipping the neck's FMU into headneck_female35.fmu")
add_custom_target(fmu ALL DEPENDS ${HN_FMU})

add_executable(test_fmu_neck tests/test_fmu_neck.c tests/fmi2_master.c)
target_include_directories(test_fmu_neck PRIVATE ${CMAKE_SOURCE_DIR}/plugin/fmi2)
target_link_libraries(test_fmu_neck PRIVATE hn_testsupport headneck_plugin ${CMAKE_DL_LIBS} m)
target_compile_options(test_fmu_neck PRIVATE ${HN_WARNINGS})
target_compile_definitions(test_fmu_neck PRIVATE HN_NECK_FMU="${HN_FMU}" HN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HN_CMAKE_COMMAND="${CMAKE_COMMAND}" HN_CLI="$<TARGET_FILE:headneck_cli>")
add_dependencies(test_fmu_neck fmu headneck_cli)
add_test(NAME test_fmu_neck COMMAND test_fmu_neck)
set_tests_properties(test_fmu_neck PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=STDOUT")

# The ABI is the API: test_abi links libheadneck.so alone (no internal
# library) and compares the exported symbols of libheadneck.so, the plugin and
# the FMU with their public headers.
add_executable(test_abi tests/test_abi.c)
target_link_libraries(test_abi PRIVATE headneck PkgConfig::CMOCKA m)
target_compile_options(test_abi PRIVATE ${HN_WARNINGS})
target_compile_definitions(test_abi PRIVATE HN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HN_LIB="$<TARGET_FILE:headneck>" HN_PLUGIN_LIB="$<TARGET_FILE:headneck_plugin>"
  HN_FMU_LIB="${HN_FMU_STAGE}/binaries/linux64/headneck_female35.so")
add_dependencies(test_abi headneck_plugin fmu)
add_test(NAME test_abi COMMAND test_abi)
set_tests_properties(test_abi PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=STDOUT")

# ---------------------------------------------------------------------------
# Installation: `cmake --install build --prefix P` (GNUInstallDirs: lib is
# lib/<multiarch> when the prefix is /usr).
#   bin/headneck                     the program (RUNPATH: its own lib/)
#   lib/libheadneck.so.*             the C API (headneck.h)
#   lib/libheadneck_plugin.so.*      the embeddable neck (headneck_plugin.h)
#   lib/headneck/headneck_female35.fmu  the FMU (binaries inside: lib, not share)
#   include/headneck/                headneck.h, headneck_plugin.h, headneck_simbody.h
#   lib/pkgconfig/headneck.pc, headneck-plugin.pc
#   lib/cmake/headneck/              find_package(headneck): headneck::headneck, headneck::plugin
#   share/headneck/models/           the bundled models, load cases, inputs, corridors and
#                                    their data's LICENSE/NOTICE files (relative paths kept)
#   share/doc/headneck/              README.md, docs/, plugin/README.md, plugin/fmi2/README.md
# Every path is relative to the prefix, so the tree can be moved: the program
# finds its libraries through $ORIGIN, the .pc files their prefix through
# ${pcfiledir}, the CMake package its through its own location. The hosts of
# plugin/hosts and the benchmarks are examples for the source tree, not
# installed.
set(HN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/headneck)
set(HN_INSTALL_MODELDIR ${HN_INSTALL_DATADIR}/models)
set(HN_INSTALL_FMUDIR ${CMAKE_INSTALL_LIBDIR}/headneck)
set(HN_INSTALL_PCDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
set(HN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/headneck)

file(RELATIVE_PATH HN_BIN_TO_LIB /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(headneck_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${HN_BIN_TO_LIB}")
set_target_properties(headneck PROPERTIES EXPORT_NAME headneck)
set_target_properties(headneck_plugin PROPERTIES EXPORT_NAME plugin)

install(TARGETS headneck_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS headneck headneck_plugin EXPORT headneckTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES src/headneck.h plugin/headneck_plugin.h plugin/headneck_simbody.h
  DESTINATION ${HN_INSTALL_INCLUDEDIR})
# headneck_simbody.h builds the neck through the library's own Simbody builder.
install(FILES src/model/simbody_neck.h DESTINATION ${HN_INSTALL_INCLUDEDIR}/model)
install(FILES ${HN_FMU} DESTINATION ${HN_INSTALL_FMUDIR})
install(DIRECTORY models/ DESTINATION ${HN_INSTALL_MODELDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
if(EXISTS ${CMAKE_SOURCE_DIR}/docs)
  install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
endif()
install(FILES plugin/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/plugin)
install(FILES plugin/fmi2/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/plugin/fmi2)

# pkg-config: the prefix is found from the .pc file's own folder.
file(RELATIVE_PATH HN_PC_TO_PREFIX /prefix/${HN_INSTALL_PCDIR} /prefix)
string(REGEX REPLACE "/$" "" HN_PC_TO_PREFIX "${HN_PC_TO_PREFIX}")
foreach(pc headneck headneck-plugin)
  configure_file(cmake/${pc}.pc.in ${CMAKE_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/${pc}.pc DESTINATION ${HN_INSTALL_PCDIR})
endforeach()

# The CMake package.
include(CMakePackageConfigHelpers)
install(EXPORT headneckTargets NAMESPACE headneck:: DESTINATION ${HN_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/headneckConfig.cmake.in
  ${CMAKE_BINARY_DIR}/headneckConfig.cmake INSTALL_DESTINATION ${HN_INSTALL_CMAKEDIR}
  PATH_VARS HN_INSTALL_MODELDIR HN_INSTALL_FMUDIR)
# Before 1.0 a minor version may break the API (see HN_SOVERSION): a request
# for 0.1 accepts 0.1.x only; from 1.0, any later 1.x.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(HN_COMPAT SameMinorVersion)
else()
  set(HN_COMPAT SameMajorVersion)
endif()
write_basic_package_version_file(${CMAKE_BINARY_DIR}/headneckConfigVersion.cmake
  COMPATIBILITY ${HN_COMPAT})
install(FILES ${CMAKE_BINARY_DIR}/headneckConfig.cmake ${CMAKE_BINARY_DIR}/headneckConfigVersion.cmake
  DESTINATION ${HN_INSTALL_CMAKEDIR})

# The install test (tests/install/test_install.sh): installs into a temporary
# prefix and builds two consumers outside the tree, with pkg-config and with
# find_package(headneck). Not in sanitizer or fuzzing builds, whose libraries
# need their sanitizer's run-time loaded first in every consumer.
if(NOT HN_SANITIZE AND NOT HN_FUZZ)
  add_test(NAME test_install COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install/test_install.sh)
  set_tests_properties(test_install PROPERTIES ENVIRONMENT
    "HN_BUILD_DIR=${CMAKE_BINARY_DIR};HN_SOURCE_DIR=${CMAKE_SOURCE_DIR};HN_CLI=$<TARGET_FILE:headneck_cli>;HN_CMAKE=${CMAKE_COMMAND};HN_CC=${CMAKE_C_COMPILER};HN_CXX=${CMAKE_CXX_COMPILER};HN_PKG_CONFIG=${PKG_CONFIG_EXECUTABLE};HN_SIMBODY_INCLUDE=${Simbody_INCLUDE_DIR};HN_VERSION=${PROJECT_VERSION};HN_SOVERSION=${HN_SOVERSION};HN_BINDIR=${CMAKE_INSTALL_BINDIR};HN_LIBDIR=${CMAKE_INSTALL_LIBDIR};HN_INCLUDEDIR=${HN_INSTALL_INCLUDEDIR};HN_MODELDIR=${HN_INSTALL_MODELDIR};HN_FMUDIR=${HN_INSTALL_FMUDIR};HN_DOCDIR=${CMAKE_INSTALL_DOCDIR}")
endif()
