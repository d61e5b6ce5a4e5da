// The refinement and convergence flags shared by `solve`, `bench` and `lifetimes` (SPEC
// section 2), declared once so every subcommand spells and documents them alike.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "solver/hr/settings.h"
#include "solver/report/report.h"

namespace strad {

// Adds --eps, --min-area, --min-area-fraction, --oracle (addRefinementOptions), then
// --max-memory (its default, a share of physical memory, set in *settings), --threads,
// --tolerance, --max-iterations, --rays and --quadrature-order (addConvergenceOptions), writing
// into *settings; the help texts show settings' current values as defaults.
void addSolverOptions(CommandLine& commandLine, SolverSettings* settings);
void addRefinementOptions(CommandLine& commandLine, SolverSettings* settings);
void addConvergenceOptions(CommandLine& commandLine, SolverSettings* settings);

// The help texts of the refinement flags, for `strad sweep`'s lists of them.
std::string epsHelp();
// Each mode's default eps, for --help.
std::string epsDefaultHelp();
std::string oracleNames();  // "bf, bf-uniform"

// The mode named `text`, or InputError(flag, ...) listing the modes.
Mode parseMode(const std::string& flag, const std::string& text);
// Adds --mode static|spacetime.
void addModeOption(CommandLine& commandLine, std::optional<Mode>* mode);

// Adds --reference FILE, a strad-reference/1 file, described by `help`.
void addReferenceOption(CommandLine& commandLine, std::string* path, const std::string& help);

// Throws InputError(destination, ...) when the report would overwrite one of the run's input
// files (SPEC section 4), e.g. `--report` given the reference's path.
void refuseInputAsReport(const std::string& destination, const std::vector<std::string>& inputs);

// Adds --report FILE (default "-", stdout).
void addReportOption(CommandLine& commandLine, std::string* destination);

// What a solving subcommand does once its flags are parsed: checks that the report can be
// written, loads the scene, refuses a report that would overwrite one of its files, checks that
// the objects' radiosity of `reportedSolutions` solutions (estimatedObjectRadiosityBytes: 1 for
// solve and lifetimes, 2 for bench, 0 for reports without objects) fits the memory cap, caps
// the threads, has `makeReport` solve and build the report, and writes it (indented by
// `indent`, as writeReport).
using ReportMaker = std::function<nlohmann::json(const Scene&, const ReportContext&)>;
void solveAndReport(const std::string& scenePath, const SolverSettings& settings,
                    const std::string& destination, int reportedSolutions,
                    const ReportMaker& makeReport, int indent = 2);

}  // namespace strad
