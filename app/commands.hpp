#pragma once
// One function per subcommand, each defined in its own app/cmd_<name>.cpp.
#include <CLI/CLI.hpp>

namespace isocurate::cli {
// (commands are added here as their stages land)
void addInfoCommand(CLI::App& app);     // app/cmd_info.cpp
void addSurfaceCommand(CLI::App& app);  // app/cmd_surface.cpp
void addSynthCommand(CLI::App& app);    // app/cmd_synth.cpp
void addDensityCommand(CLI::App& app);  // app/cmd_density.cpp
void addCriticalCommand(CLI::App& app); // app/cmd_critical.cpp
void addFeaturesCommand(CLI::App& app); // app/cmd_features.cpp
void addCurateCommand(CLI::App& app);   // app/cmd_curate.cpp
void addSpectrumCommand(CLI::App& app);  // app/cmd_spectrum.cpp
void addSelectCommand(CLI::App& app);    // app/cmd_select.cpp
void addReportCommand(CLI::App& app);    // app/cmd_report.cpp
}  // namespace isocurate::cli
