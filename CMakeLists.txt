cmake_minimum_required(VERSION 3.25)
project(erosim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EROSIM_NATIVE "Compile with -march=native" OFF)
set(EROSIM_ARCH_FLAGS "" CACHE STRING "Extra architecture flags, e.g. -march=x86-64-v3")
option(EROSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EROSIM_WERROR "Treat warnings as errors" OFF)
option(EROSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EROSIM_BUILD_BENCH "Build the benchmarks in bench/" ON)
# The fuzz harness of the input readers (tests/fuzz, scripts/fuzz.sh); implies EROSIM_SANITIZE.
option(EROSIM_BUILD_FUZZ "Build the fuzz harness of the TOML, CSV and STL readers" OFF)

find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(muparser REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# Flags shared by every erosim target.
add_library(erosim_options INTERFACE)
target_compile_options(erosim_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Wno-missing-field-initializers $<$<BOOL:${EROSIM_WERROR}>:-Werror>)
if(EROSIM_NATIVE)
  target_compile_options(erosim_options INTERFACE -march=native)
endif()
if(EROSIM_ARCH_FLAGS)
  separate_arguments(_arch UNIX_COMMAND "${EROSIM_ARCH_FLAGS}")
  target_compile_options(erosim_options INTERFACE ${_arch})
endif()
if(EROSIM_BUILD_FUZZ)
  # libFuzzer where the compiler has it (clang), else the mutation driver of tests/fuzz, fed by
  # GCC's or clang's trace-pc edge callbacks.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(_engine libfuzzer)
  else()
    set(_engine driver)
  endif()
  set(EROSIM_FUZZ_ENGINE ${_engine} CACHE STRING "Fuzz engine: libfuzzer (clang) or driver (any compiler)")
  if(EROSIM_FUZZ_ENGINE STREQUAL "libfuzzer")
    target_compile_options(erosim_options INTERFACE -fsanitize=fuzzer-no-link)
  else()
    # (the test program brings its own callback: the driver defines it for the real targets)
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_FLAGS -fsanitize-coverage=trace-pc)
    check_cxx_source_compiles("extern \"C\" void __sanitizer_cov_trace_pc() {}\nint main() { return 0; }"
      EROSIM_HAVE_TRACE_PC)
    unset(CMAKE_REQUIRED_FLAGS)
    if(EROSIM_HAVE_TRACE_PC)
      target_compile_options(erosim_options INTERFACE -fsanitize-coverage=trace-pc)
    endif()
  endif()
  message(STATUS "erosim: fuzz harness with ${EROSIM_FUZZ_ENGINE}")
endif()
if(EROSIM_SANITIZE OR EROSIM_BUILD_FUZZ)
  # float-cast-overflow: GCC's `undefined` leaves it out (1e30 cast to an integer is UB)
  target_compile_options(erosim_options INTERFACE -fsanitize=address,undefined,float-cast-overflow
    -fno-omit-frame-pointer)
  target_link_options(erosim_options INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
target_include_directories(erosim_options INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(erosim_options INTERFACE EROSIM_VERSION="${PROJECT_VERSION}")

# One library target per module (SPEC §3); links go downward only.
function(erosim_module name)
  cmake_parse_arguments(M "" "" "DEPENDS" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/erosim/${name}/*.cpp)
  add_library(erosim_${name} STATIC ${_src})
  target_link_libraries(erosim_${name} PUBLIC erosim_options ${M_DEPENDS})
  set_target_properties(erosim_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

erosim_module(core DEPENDS fmt::fmt OpenMP::OpenMP_CXX)
target_link_libraries(erosim_core PRIVATE tomlplusplus::tomlplusplus)
# The git commit of the tree, for a run's provenance: checked at every build, recompiled on change.
set(_build_info ${PROJECT_BINARY_DIR}/generated/build_info.cpp)
set(_build_info_args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${_build_info} -P
  ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_build_info_args})
add_custom_target(erosim_build_info COMMAND ${CMAKE_COMMAND} ${_build_info_args} BYPRODUCTS ${_build_info})
target_sources(erosim_core PRIVATE ${_build_info})
add_dependencies(erosim_core erosim_build_info)
erosim_module(geotech DEPENDS erosim_core muparser::muparser Eigen3::Eigen)
erosim_module(dem DEPENDS erosim_geotech)
erosim_module(mesh DEPENDS erosim_core Eigen3::Eigen)
erosim_module(cfd DEPENDS erosim_mesh Eigen3::Eigen)
erosim_module(scour DEPENDS erosim_cfd erosim_geotech)
erosim_module(cfddem DEPENDS erosim_cfd erosim_dem)
# The test rigs (apparatus) as models: above the numerics, below the case types.
erosim_module(rigs DEPENDS erosim_scour erosim_cfddem)
erosim_module(cases DEPENDS erosim_geotech erosim_dem erosim_cfd erosim_scour erosim_cfddem erosim_rigs)
# Sweeps: one case over a table of parameter values, on local cores, MPI ranks or Slurm arrays.
# Open MPI is optional (Debian's libopenmpi-dev): without it a sweep runs on the local cores.
option(EROSIM_MPI "Build the MPI sweep runner when MPI is found" ON)
erosim_module(sweep DEPENDS erosim_cases)
if(EROSIM_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(erosim_sweep PUBLIC MPI::MPI_CXX)
  target_compile_definitions(erosim_sweep PRIVATE EROSIM_HAVE_MPI)
  message(STATUS "erosim: MPI sweeps (MPI ${MPI_CXX_VERSION})")
else()
  message(STATUS "erosim: no MPI found; sweeps run on the local cores only")
endif()
include(cmake/embed_demo.cmake)
erosim_embed_demo_files(${PROJECT_BINARY_DIR}/generated/demo_data.cpp
  scour/jet.toml
  interpret/efa_table31_smooth.toml interpret/efa_table31_readings.csv
  erosion_function/table.toml erosion_function/efa_clay.csv
  interpret/jet.toml interpret/jet_readings.csv
  critical/sand_2mm.toml
  gsd/stability_G1S3.toml gsd/G1S3.csv
  infill/contraction_scour.toml infill/hydrograph.csv
  track/grain_5mm.toml track/grain_5mm.csv)
target_sources(erosim_cases PRIVATE ${PROJECT_BINARY_DIR}/generated/demo_data.cpp)

add_library(liberosim INTERFACE)
target_link_libraries(liberosim INTERFACE erosim_cases erosim_sweep)

file(GLOB _cli_src CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/cli/*.cpp)
add_executable(erosim ${_cli_src})
target_link_libraries(erosim PRIVATE liberosim CLI11::CLI11)

if(EROSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EROSIM_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(EROSIM_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
