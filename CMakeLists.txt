cmake_minimum_required(VERSION 3.20)
project(isocurate VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ISOCURATE_BUILD_TESTS "Build the tests" ON)
option(ISOCURATE_BUILD_BENCH "Build the benchmarks" ON)

find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 QUIET)
find_package(muparser REQUIRED)
find_package(PNG REQUIRED)

# One library holding every pipeline stage: src/<stage>/*.cpp. Each stage exposes one public
# header, src/<stage>/<stage>.hpp; includes are written "stage/header.hpp".
file(GLOB ISOCURATE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/*.cpp)
list(FILTER ISOCURATE_SOURCES EXCLUDE REGEX "huge_page_new\\.cpp$")
add_library(isocurate_lib STATIC ${ISOCURATE_SOURCES})
# The executables' allocation policy (huge pages for large blocks): linked into the CLI, tests
# and benchmarks, not into the library (see the file).
add_library(isocurate_huge_pages OBJECT ${PROJECT_SOURCE_DIR}/src/common/huge_page_new.cpp)
target_include_directories(isocurate_huge_pages PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(isocurate_huge_pages PRIVATE -Wall -Wextra)
target_include_directories(isocurate_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(isocurate_lib PUBLIC CGAL::CGAL TBB::tbb Eigen3::Eigen ZLIB::ZLIB fmt::fmt
                                           nlohmann_json::nlohmann_json muparser::muparser PNG::PNG)
target_compile_options(isocurate_lib PRIVATE -Wall -Wextra)
# CGAL: keep the exact kernels' rounding-mode checks off in release builds (documented CGAL practice).
target_compile_definitions(isocurate_lib PUBLIC CGAL_DISABLE_ROUNDING_MATH_CHECK)

# The HTML report's script and style: web/dist (committed; rebuilt from web/src with `npm run
# build` in web/) embedded as string literals, so building the C++ needs no npm.
set(ISOCURATE_REPORT_ASSETS ${PROJECT_SOURCE_DIR}/web/dist/report.bundle.js ${PROJECT_SOURCE_DIR}/web/dist/report.bundle.css)
set(ISOCURATE_REPORT_HEADER ${PROJECT_BINARY_DIR}/generated/output/report_assets.hpp)
add_custom_command(
  OUTPUT ${ISOCURATE_REPORT_HEADER}
  COMMAND ${CMAKE_COMMAND} -DJS=${PROJECT_SOURCE_DIR}/web/dist/report.bundle.js
          -DCSS=${PROJECT_SOURCE_DIR}/web/dist/report.bundle.css -DOUT=${ISOCURATE_REPORT_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/embed_report_assets.cmake
  DEPENDS ${ISOCURATE_REPORT_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/embed_report_assets.cmake
  COMMENT "Embedding the HTML report's script and style")
target_sources(isocurate_lib PRIVATE ${ISOCURATE_REPORT_HEADER})
target_include_directories(isocurate_lib PRIVATE ${PROJECT_BINARY_DIR}/generated)

file(GLOB ISOCURATE_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/*.cpp)
add_executable(isocurate ${ISOCURATE_APP_SOURCES})
target_link_libraries(isocurate PRIVATE isocurate_lib isocurate_huge_pages)
target_compile_options(isocurate PRIVATE -Wall -Wextra)

if(ISOCURATE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ISOCURATE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
