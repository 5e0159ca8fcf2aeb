cmake_minimum_required(VERSION 3.16)
# C as well as CXX: FindHDF5's C component try-compiles a C file.
project(flotsam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FLOTSAM_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(FLOTSAM_TESTS "Build the GoogleTest suites" ON)
option(FLOTSAM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLOTSAM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

# Before any target, so that the library, the executable, the tests and the fuzz targets all get
# the same instrumentation: a sanitizer sees only the code it was compiled into. Fuzzing implies
# both sanitizers, with undefined behaviour fatal (else libFuzzer never hears of it), and
# coverage feedback in our code, not only in the fuzz targets.
if(FLOTSAM_SANITIZE OR FLOTSAM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FLOTSAM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link -fno-sanitize-recover=undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Bullet in double precision (METHOD.md section 5): Debian's *-float64 libraries, found
# directly, because Debian's BulletConfig.cmake has a relative include path and names a
# library that is not installed. They need BT_USE_DOUBLE_PRECISION on every file that
# includes a Bullet header.
find_path(BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
foreach(lib BulletDynamics BulletCollision LinearMath)
  find_library(BULLET_${lib}_FLOAT64 NAMES ${lib}-float64 REQUIRED)
  list(APPEND BULLET_FLOAT64_LIBRARIES ${BULLET_${lib}_FLOAT64})
endforeach()

file(GLOB_RECURSE FLOTSAM_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/core/*.cpp ${CMAKE_SOURCE_DIR}/src/sph/*.cpp
  ${CMAKE_SOURCE_DIR}/src/frontier/*.cpp ${CMAKE_SOURCE_DIR}/src/geometry/*.cpp
  ${CMAKE_SOURCE_DIR}/src/io/*.cpp ${CMAKE_SOURCE_DIR}/src/run/*.cpp
  ${CMAKE_SOURCE_DIR}/src/body/*.cpp ${CMAKE_SOURCE_DIR}/src/impact/*.cpp)

# The commit that a validation report names, taken when CMake configures (so a commit made since
# shows only after the next configure). A generated header rather than a compile definition:
# configure_file rewrites it only when the commit changes, and only report.cpp includes it.
set(FLOTSAM_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE FLOTSAM_GIT_DESCRIBE
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE FLOTSAM_GIT_RESULT)
  if(FLOTSAM_GIT_RESULT EQUAL 0 AND FLOTSAM_GIT_DESCRIBE)
    set(FLOTSAM_GIT_COMMIT "${FLOTSAM_GIT_DESCRIBE}")
  endif()
endif()
configure_file(${CMAKE_SOURCE_DIR}/src/run/git_commit.hpp.in
  ${CMAKE_BINARY_DIR}/generated/flotsam/git_commit.hpp @ONLY)

add_library(flotsam_lib STATIC ${FLOTSAM_SOURCES})
set_target_properties(flotsam_lib PROPERTIES OUTPUT_NAME flotsam)
target_include_directories(flotsam_lib PUBLIC ${CMAKE_SOURCE_DIR}/include
  SYSTEM PUBLIC ${BULLET_INCLUDE_DIR}
  PRIVATE ${HDF5_INCLUDE_DIRS} ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(flotsam_lib PUBLIC BT_USE_DOUBLE_PRECISION
  PRIVATE ${HDF5_DEFINITIONS} FLOTSAM_VERSION="${PROJECT_VERSION}")
target_compile_options(flotsam_lib PRIVATE -Wall -Wextra -Wpedantic)
if(FLOTSAM_NATIVE)
  target_compile_options(flotsam_lib PUBLIC -march=native)
endif()
target_link_libraries(flotsam_lib PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE assimp::assimp yaml-cpp ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES}
  PUBLIC ${BULLET_FLOAT64_LIBRARIES})

add_executable(flotsam src/app/main.cpp)
file(GLOB FLOTSAM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
list(REMOVE_ITEM FLOTSAM_APP_SOURCES ${CMAKE_SOURCE_DIR}/src/app/main.cpp)
target_sources(flotsam PRIVATE ${FLOTSAM_APP_SOURCES})
target_compile_options(flotsam PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(flotsam PRIVATE flotsam_lib CLI11::CLI11)

if(FLOTSAM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLOTSAM_FUZZ)
  add_subdirectory(fuzz)
endif()
