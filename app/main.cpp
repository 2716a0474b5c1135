// isocurate: select and curate isosurfaces of 3D scalar volumes by their topology.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "common/error.hpp"
#include "common/malloc_huge_pages.hpp"

int main(int argc, char** argv) {
  isocurate::reexecWithMallocHugePages(argv);  // glibc's huge pages for malloc (huge_page_new.cpp)
  CLI::App app{
      "isocurate: topology-based selection and curation of level sets (isosurfaces) of 3D maps "
      "and atomic models"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "isocurate 0.1.0");
  isocurate::cli::addInfoCommand(app);
  isocurate::cli::addDensityCommand(app);
  isocurate::cli::addSurfaceCommand(app);
  isocurate::cli::addSynthCommand(app);
  isocurate::cli::addCriticalCommand(app);
  isocurate::cli::addFeaturesCommand(app);
  isocurate::cli::addCurateCommand(app);
  isocurate::cli::addSpectrumCommand(app);
  isocurate::cli::addSelectCommand(app);
  isocurate::cli::addReportCommand(app);
  isocurate::cli::addRenderCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const isocurate::InputError& e) {
    std::fprintf(stderr, "isocurate: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isocurate: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
