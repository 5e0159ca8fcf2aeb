find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB FLOTSAM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(flotsam_tests ${FLOTSAM_TEST_SOURCES})
target_link_libraries(flotsam_tests PRIVATE flotsam_lib GTest::gtest GTest::gtest_main
  ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_include_directories(flotsam_tests PRIVATE ${CMAKE_SOURCE_DIR}/include ${HDF5_INCLUDE_DIRS})
target_compile_definitions(flotsam_tests PRIVATE
  FLOTSAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FLOTSAM_BINARY="$<TARGET_FILE:flotsam>")
add_dependencies(flotsam_tests flotsam)
# A sanitized build runs the case tests several times slower; give them room rather than let a
# timeout hide a finding.
if(FLOTSAM_SANITIZE)
  set(FLOTSAM_TEST_TIMEOUT 3600)
else()
  set(FLOTSAM_TEST_TIMEOUT 600)
endif()
gtest_discover_tests(flotsam_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT ${FLOTSAM_TEST_TIMEOUT})
add_subdirectory(bench)
