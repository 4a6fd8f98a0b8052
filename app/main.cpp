// hexafly: the program. With --headless EXPERIMENT it runs a scripted experiment and writes
// its results; without it, it opens the workbench (not built yet: it says so and runs the
// headless reproduction instead).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"
#include "console_progress.h"
#include "experiments/cpg_experiment.h"
#include "io/output_dir.h"

#ifndef HEXAFLY_VERSION
#define HEXAFLY_VERSION "unknown"
#endif

namespace {

int runHeadless(const hexafly::cli::Invocation& inv) {
    using namespace hexafly;
    OutputDir out;
    try {
        out.prepare(inv.outDir ? std::filesystem::path(*inv.outDir) : OutputDir::defaultFor(inv.experiment));
    } catch (const std::exception& e) {
        std::cerr << "hexafly: " << e.what() << "\n";
        return 2;
    }
    try {
        ConsoleProgress progress(inv.experiment, inv.cpg.durationS, !inv.quiet);
        const auto result = runCpgExperiment(inv.cpg, out, [&](double f, double t) { progress.update(f, t); });
        progress.finish();
        std::cout << "hexafly: cpg experiment done\n"
                  << "  summary: " << result.summaryFile << "\n"
                  << "  series:  " << result.csvFile << "\n";
        if (result.lagsMeasured)
            std::printf("  worst lag error vs imposed phases: %.3f deg\n", result.maxLagErrorDeg);
        std::cout << "results are in " << out.path().string() << "\n";
        return 0;
    } catch (const std::invalid_argument& e) {
        out.abandon();
        std::cerr << "hexafly: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        out.abandon();
        std::cerr << "hexafly: run failed: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace

int main(int argc, char** argv) {
    using namespace hexafly::cli;
    Invocation inv;
    try {
        inv = parse(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const UsageError& e) {
        std::cerr << "hexafly: " << e.what() << "\n(see hexafly --help)\n";
        return 2;
    }
    switch (inv.mode) {
    case Mode::Help: std::cout << helpText(); return 0;
    case Mode::Version: std::cout << "hexafly " << HEXAFLY_VERSION << "\n"; return 0;
    case Mode::Headless: return runHeadless(inv);
    case Mode::Gui:
        std::cerr << "hexafly: the interactive workbench is not built yet; running the headless "
                     "reproduction (hexafly --headless cpg) instead\n";
        inv.mode = Mode::Headless;
        inv.experiment = "cpg";
        return runHeadless(inv);
    }
    return 0;
}
