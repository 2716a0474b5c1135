find_package(GTest REQUIRED)
include(GoogleTest)
# Every tests/*_test.cpp is one test program. Tests read real data from ../shared/data
# (ISOCURATE_DATA_DIR), the bundled samples from data/ (ISOCURATE_SAMPLE_DIR) and documents the
# code must agree with from the source tree (ISOCURATE_SOURCE_DIR).
file(GLOB ISOCURATE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${ISOCURATE_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE isocurate_lib isocurate_huge_pages GTest::gtest GTest::gtest_main)
  target_compile_definitions(${test_name} PRIVATE
    ISOCURATE_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    ISOCURATE_SAMPLE_DIR="${PROJECT_SOURCE_DIR}/data"
    ISOCURATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ISOCURATE_BINARY="$<TARGET_FILE:isocurate>")
  add_dependencies(${test_name} isocurate)
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()

# The interactive HTML report in a real browser (issue 6): node drives Debian's headless Chromium
# through playwright-core. The fixture installs web/'s locked npm packages into the build tree.
find_program(ISOCURATE_NODE node)
if(NOT ISOCURATE_NODE)
  set(ISOCURATE_NODE node)  # the test then fails, saying so: scripts/setup installs Node.js
endif()
set(ISOCURATE_WEB_BUILD ${PROJECT_BINARY_DIR}/web)
add_test(NAME report_web_deps
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_web_deps.sh ${PROJECT_SOURCE_DIR}/web ${ISOCURATE_WEB_BUILD})
set_tests_properties(report_web_deps PROPERTIES FIXTURES_SETUP report_web TIMEOUT 600)
add_test(NAME report_bundle_current
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_bundle_current.sh ${PROJECT_SOURCE_DIR}/web ${ISOCURATE_WEB_BUILD})
set_tests_properties(report_bundle_current PROPERTIES FIXTURES_REQUIRED report_web TIMEOUT 300)
add_test(NAME report_browser COMMAND ${ISOCURATE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.mjs)
set_tests_properties(report_browser PROPERTIES FIXTURES_REQUIRED report_web TIMEOUT 900
  ENVIRONMENT "ISOCURATE_BINARY=$<TARGET_FILE:isocurate>;ISOCURATE_SAMPLE_DIR=${PROJECT_SOURCE_DIR}/data;ISOCURATE_NODE_MODULES=${ISOCURATE_WEB_BUILD}/node_modules;ISOCURATE_WORK_DIR=${PROJECT_BINARY_DIR}/report_browser")
