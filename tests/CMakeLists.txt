find_package(GTest REQUIRED)
include(GoogleTest)
# Every tests/*_test.cpp is one test program. Tests read real data from ../shared/data
# (ISOCURATE_DATA_DIR), the bundled samples from data/ (ISOCURATE_SAMPLE_DIR) and documents the
# code must agree with from the source tree (ISOCURATE_SOURCE_DIR).
file(GLOB ISOCURATE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${ISOCURATE_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE isocurate_lib GTest::gtest GTest::gtest_main)
  target_compile_definitions(${test_name} PRIVATE
    ISOCURATE_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    ISOCURATE_SAMPLE_DIR="${PROJECT_SOURCE_DIR}/data"
    ISOCURATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ISOCURATE_BINARY="$<TARGET_FILE:isocurate>")
  add_dependencies(${test_name} isocurate)
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()
