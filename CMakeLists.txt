cmake_minimum_required(VERSION 3.20)
project(railwear VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RAILWEAR_WERROR "Treat warnings as errors (CI)" OFF)
option(RAILWEAR_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

# Link-time optimisation: the compiler inlines across the libraries' files (the profile splines into
# the contact geometry, the lookups into the right-hand side). The results are the same to the bit
# and the campaign runs about 2 % faster (docs/performance.md); the build takes about a minute more.
option(RAILWEAR_IPO "Link-time optimisation when the compiler supports it (not with the sanitizers)" ON)
if(RAILWEAR_IPO AND NOT RAILWEAR_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT RW_IPO_OK OUTPUT RW_IPO_WHY LANGUAGES C CXX)
  if(RW_IPO_OK)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  else()
    message(STATUS "railwear: no link-time optimisation: ${RW_IPO_WHY}")
  endif()
endif()

# Profile-guided optimisation, driven by tools/build-pgo.sh: phase "generate" builds a program that
# counts its branches and calls into RAILWEAR_PGO_DIR while it runs a training job; phase "use"
# builds again with those counts (hot paths laid out and inlined for them). Neither flag changes the
# floating-point operations (no -ffast-math, no FMA in x86-64's baseline), so the results are the
# same to the bit; the campaign runs 7–8 % faster (docs/performance.md).
set(RAILWEAR_PGO "" CACHE STRING "Profile-guided optimisation phase: empty (off), generate or use")
set(RAILWEAR_PGO_DIR "${CMAKE_BINARY_DIR}/pgo-data" CACHE PATH "Directory of the profile counts")
if(RAILWEAR_PGO STREQUAL "generate")
  add_compile_options(-fprofile-generate -fprofile-update=atomic "-fprofile-dir=${RAILWEAR_PGO_DIR}")
  add_link_options(-fprofile-generate)
elseif(RAILWEAR_PGO STREQUAL "use")
  # counts missing for code the training did not run (tests, benches) are no error
  add_compile_options(-fprofile-use -fprofile-correction -Wno-missing-profile "-fprofile-dir=${RAILWEAR_PGO_DIR}")
elseif(NOT RAILWEAR_PGO STREQUAL "")
  message(FATAL_ERROR "RAILWEAR_PGO must be empty, generate or use, not '${RAILWEAR_PGO}'")
endif()

add_compile_definitions(_POSIX_C_SOURCE=200809L)
set(RW_C_WARNINGS -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion)
if(RAILWEAR_WERROR)
  list(APPEND RW_C_WARNINGS -Werror)
endif()
if(RAILWEAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig) # released at the end of a report
find_package(GSL REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunlinsolband sunlinsolklu sunmatrixdense
  sunmatrixband sunmatrixsparse)
find_package(CGAL REQUIRED)
find_library(MATH_LIB m)
find_package(OpenMP REQUIRED COMPONENTS C)
option(RAILWEAR_MPI "Build the railwear executable itself with MPI (OpenMPI)" OFF)
if(RAILWEAR_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
else()
  find_package(MPI QUIET COMPONENTS C)  # when present, railwear-mpi is built beside railwear
endif()

# libdyn: one dynamics run (profiles, contact, track, vehicle, integration)
file(GLOB DYN_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/libdyn/src/*.c)
add_library(dyn STATIC ${DYN_SOURCES})
target_include_directories(dyn PUBLIC ${CMAKE_SOURCE_DIR}/libdyn/include PRIVATE ${CMAKE_SOURCE_DIR}/libdyn/src)
target_compile_options(dyn PRIVATE ${RW_C_WARNINGS})
target_link_libraries(dyn PUBLIC ZLIB::ZLIB GSL::gsl SUNDIALS::cvode SUNDIALS::nvecserial
  SUNDIALS::sunlinsoldense SUNDIALS::sunlinsolband SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixdense
  SUNDIALS::sunmatrixband SUNDIALS::sunmatrixsparse ${MATH_LIB})

# libwear: wear laws, profile update, measurement; CGAL stays in libwear/src/geom_cgal.cpp
file(GLOB WEAR_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/libwear/src/*.c ${CMAKE_SOURCE_DIR}/libwear/src/*.cpp)
add_library(wear STATIC ${WEAR_SOURCES})
target_include_directories(wear PUBLIC ${CMAKE_SOURCE_DIR}/libwear/include PRIVATE ${CMAKE_SOURCE_DIR}/libwear/src)
target_compile_options(wear PRIVATE $<$<COMPILE_LANGUAGE:C>:${RW_C_WARNINGS}>)
target_link_libraries(wear PUBLIC dyn PRIVATE CGAL::CGAL)
if(RAILWEAR_SANITIZE)
  # CGAL's arrangement iterators trip UBSan's vptr check inside CGAL's own headers
  set_source_files_properties(${CMAKE_SOURCE_DIR}/libwear/src/geom_cgal.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()

# pipeline + CLI
file(GLOB PIPE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/pipeline/*.c)
add_executable(railwear ${PIPE_SOURCES})
target_include_directories(railwear PRIVATE ${CMAKE_SOURCE_DIR}/pipeline)
target_compile_options(railwear PRIVATE ${RW_C_WARNINGS})
target_compile_definitions(railwear PRIVATE RAILWEAR_VERSION="${PROJECT_VERSION}"
  RAILWEAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(railwear PRIVATE wear dyn PkgConfig::YAML PkgConfig::CAIRO PkgConfig::FONTCONFIG OpenMP::OpenMP_C)
if(RAILWEAR_MPI)
  target_compile_definitions(railwear PRIVATE RW_HAVE_MPI=1)
  target_link_libraries(railwear PRIVATE MPI::MPI_C)
elseif(MPI_C_FOUND)
  # the same program with MPI: mpirun -np N build/railwear-mpi campaign ... (tests/cli/campaign_mpi.sh)
  add_executable(railwear-mpi ${PIPE_SOURCES})
  target_include_directories(railwear-mpi PRIVATE ${CMAKE_SOURCE_DIR}/pipeline)
  target_compile_options(railwear-mpi PRIVATE ${RW_C_WARNINGS})
  target_compile_definitions(railwear-mpi PRIVATE RAILWEAR_VERSION="${PROJECT_VERSION}"
    RAILWEAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RW_HAVE_MPI=1)
  target_link_libraries(railwear-mpi PRIVATE wear dyn PkgConfig::YAML PkgConfig::CAIRO PkgConfig::FONTCONFIG OpenMP::OpenMP_C MPI::MPI_C)
  set_target_properties(railwear-mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
set_target_properties(railwear PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

set(RW_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared CACHE PATH "shared/ folder with reference data")
enable_testing()
add_subdirectory(tests)

# Benchmarks (not tests): every bench/bench_*.c is an executable; run with tools/bench.sh
file(GLOB BENCHES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/bench_*.c)
foreach(src ${BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${RW_C_WARNINGS})
  target_compile_definitions(${name} PRIVATE RW_SHARED_DIR="${RW_SHARED_DIR}" RW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE wear dyn)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
