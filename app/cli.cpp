#include "cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace hexafly::cli {

namespace {

double parseNumber(const std::string& option, const std::string& text) {
    if (text.empty())
        throw UsageError("option " + option + " needs a number, got an empty value");
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(v))
        throw UsageError("option " + option + ": '" + text + "' is not a finite number");
    return v;
}

double parsePositive(const std::string& option, const std::string& text, double max) {
    const double v = parseNumber(option, text);
    if (v <= 0.0)
        throw UsageError("option " + option + " must be > 0, got " + text);
    if (v > max) {
        std::ostringstream s;
        s << "option " << option << " must be at most " << max << ", got " << text;
        throw UsageError(s.str());
    }
    return v;
}

std::uint64_t parseSeed(const std::string& text) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        throw UsageError("option --seed needs a non-negative integer, got '" + text + "'");
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
    if (errno == ERANGE)
        throw UsageError("option --seed: '" + text + "' is too large for a 64-bit seed");
    return v;
}

}  // namespace

PhasePair parsePhases(const std::string& text) {
    const auto comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
        throw UsageError("option --phases needs two angles PHI2,PHI3 in degrees (e.g. 270,180), got '" + text + "'");
    const double p2 = parseNumber("--phases", text.substr(0, comma));
    const double p3 = parseNumber("--phases", text.substr(comma + 1));
    for (double p : {p2, p3})
        if (p < 0.0 || p >= 360.0)
            throw UsageError("option --phases: each angle must be in [0, 360) degrees, got '" + text + "'");
    return {p2, p3};
}

std::string helpText() {
    return R"(hexafly - a workbench for CNN-CPG hexapod locomotion

Usage:
  hexafly                          open the workbench (until the GUI lands: runs the
                                   headless reproduction and says so)
  hexafly --headless EXPERIMENT [options]
  hexafly --help | --version

Experiments:
  cpg        the CNN central pattern generator alone (no robot): every command cell's
             state, every leg's coxa/femur/tibia command, and each leg's measured lag
             behind L1. Writes DIR/summary.json and DIR/cpg.csv.

Options of cpg:
  --gait G1|G2|G3      gait preset of Table 5.1 (default G1): G1 = 270,180,
                       G2 = 240,120, G3 (tripod) = 180,0
  --phases PHI2,PHI3   lags of L2 and L3 behind L1 in degrees, each in [0, 360);
                       R2 and R3 follow in antiphase. Overrides --gait.
  --duration S         simulated time in seconds, > 0 (default 30)
  --seed N             seed of the random initial states, integer >= 0 (default 1)
  --out DIR            output folder, created if missing
                       (default results/cpg-YYYYmmdd-HHMMSS)
  --k K                coupling gain of the command network, > 0
                       (default 1.3 x k_min; a k below k_min runs with a warning)
  --period S           stepping period in seconds, > 0 (default 1.5)
  --dt S               controller tick in seconds, in (0, 0.05] (default 0.001)
  --sample S           interval between CSV rows in seconds, >= dt (default 0.01)
  --phase-sign lag|lead  read phases as lags behind L1 (default) or, as Eq. 5.6
                       literally does, as leads
  --output tanh|pwl    cell output function (default tanh; pwl = original CNN)
  --quiet              no progress lines on stderr

Exit status: 0 success, 1 run failed, 2 bad command line.
)";
}

Invocation parse(const std::vector<std::string>& args) {
    Invocation inv;
    if (args.empty())
        return inv;
    std::size_t i = 0;
    auto value = [&](const std::string& opt) -> std::string {
        if (i + 1 >= args.size())
            throw UsageError("option " + opt + " needs a value");
        return args[++i];
    };
    bool gaitGiven = false, phasesGiven = false;
    for (; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            inv.mode = Mode::Help;
            return inv;
        }
        if (a == "--version") {
            inv.mode = Mode::Version;
            return inv;
        }
        if (a == "--headless") {
            inv.mode = Mode::Headless;
            inv.experiment = value(a);
            if (inv.experiment != "cpg")
                throw UsageError("unknown experiment '" + inv.experiment + "' (known: cpg)");
        } else if (a == "--gait") {
            const std::string g = value(a);
            const auto gait = parseGait(g);
            if (!gait)
                throw UsageError("unknown gait '" + g + "' (known: G1, G2, G3)");
            inv.cpg.gait = *gait;
            if (!phasesGiven)
                inv.cpg.controller.phases = gaitPhases(*gait);
            gaitGiven = true;
        } else if (a == "--phases") {
            inv.cpg.controller.phases = parsePhases(value(a));
            inv.cpg.gait.reset();
            phasesGiven = true;
        } else if (a == "--duration") {
            inv.cpg.durationS = parsePositive(a, value(a), 1e6);
        } else if (a == "--seed") {
            inv.cpg.seed = parseSeed(value(a));
        } else if (a == "--out") {
            inv.outDir = value(a);
            if (inv.outDir->empty())
                throw UsageError("option --out needs a folder name");
        } else if (a == "--k") {
            inv.cpg.controller.k = parsePositive(a, value(a), 1e4);
        } else if (a == "--period") {
            inv.cpg.controller.stepPeriodS = parsePositive(a, value(a), 1e3);
        } else if (a == "--dt") {
            inv.cpg.dtS = parsePositive(a, value(a), 0.05);
        } else if (a == "--sample") {
            inv.cpg.sampleDtS = parsePositive(a, value(a), 1e3);
        } else if (a == "--phase-sign") {
            const std::string s = value(a);
            if (s == "lag")
                inv.cpg.controller.phaseSign = -1;
            else if (s == "lead")
                inv.cpg.controller.phaseSign = +1;
            else
                throw UsageError("option --phase-sign must be 'lag' or 'lead', got '" + s + "'");
        } else if (a == "--output") {
            const std::string s = value(a);
            if (s == "tanh")
                inv.cpg.controller.cell.output = CellOutput::Tanh;
            else if (s == "pwl")
                inv.cpg.controller.cell.output = CellOutput::PiecewiseLinear;
            else
                throw UsageError("option --output must be 'tanh' or 'pwl', got '" + s + "'");
        } else if (a == "--quiet") {
            inv.quiet = true;
        } else {
            throw UsageError("unknown option '" + a + "'");
        }
    }
    if (gaitGiven && phasesGiven)
        inv.cpg.gait.reset();
    if (inv.mode != Mode::Headless && args.size() > 0)
        throw UsageError("experiment options need --headless EXPERIMENT");
    if (inv.cpg.sampleDtS < inv.cpg.dtS)
        throw UsageError("option --sample must be >= --dt");
    return inv;
}

}  // namespace hexafly::cli
