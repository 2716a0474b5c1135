find_package(benchmark QUIET)
# Every bench/*_bench.cpp is one benchmark program (Google Benchmark where it is installed).
if(benchmark_FOUND)
  file(GLOB ISOCURATE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
  foreach(bench_source ${ISOCURATE_BENCHES})
    get_filename_component(bench_name ${bench_source} NAME_WE)
    add_executable(${bench_name} ${bench_source})
    target_link_libraries(${bench_name} PRIVATE isocurate_lib isocurate_huge_pages benchmark::benchmark)
    target_compile_definitions(${bench_name} PRIVATE
      ISOCURATE_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  endforeach()
endif()

# Optional, benchmark-only: VTK's vtkFlyingEdges3D as the reference for isosurface extraction
# (Debian libvtk9-dev, installed by scripts/setup --bench). The library never links VTK.
if(benchmark_FOUND AND TARGET isosurface_bench)
  find_package(VTK QUIET COMPONENTS CommonCore CommonDataModel FiltersCore)
  if(VTK_FOUND)
    target_link_libraries(isosurface_bench PRIVATE ${VTK_LIBRARIES})
    target_compile_definitions(isosurface_bench PRIVATE ISOCURATE_HAVE_VTK)
    vtk_module_autoinit(TARGETS isosurface_bench MODULES ${VTK_LIBRARIES})
    message(STATUS "isosurface_bench: comparing with VTK ${VTK_VERSION} vtkFlyingEdges3D")
  else()
    message(STATUS "isosurface_bench: VTK not found, no vtkFlyingEdges3D comparison")
  endif()
endif()
