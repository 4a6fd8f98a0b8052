#include "lab/runners/cpg_experiment.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/cnn/rotation.h"
#include "core/cpg/cpg_controller.h"
#include "core/io/atomic_file.h"
#include "core/params/signals.h"

namespace hexafly {

namespace {
void validate(const CpgExperimentConfig& c) {
    if (!std::isfinite(c.durationS) || c.durationS <= 0.0)
        throw std::invalid_argument("duration must be a finite number of seconds > 0");
    if (!std::isfinite(c.dtS) || c.dtS <= 0.0 || c.dtS > 0.02)
        throw std::invalid_argument("dt must be in (0, 0.02] s");
    if (!std::isfinite(c.sampleDtS) || c.sampleDtS < c.dtS)
        throw std::invalid_argument("CSV sample interval must be >= dt");
}

// The controller's constants, the stability bound and the measured lags.
void summarise(const CpgController& ctl, CpgExperimentResult& result) {
    const auto imposed = legLags(ctl.phases());
    nlohmann::ordered_json& j = result.results;
    j["phases_deg"] = {{"phi2", ctl.phases().phi2}, {"phi3", ctl.phases().phi3}};
    j["phase_sign"] = ctl.network().phaseSign();
    j["cell_period_model"] = ctl.cycle().period;
    j["cell_x1_amplitude"] = ctl.cycle().x1Amplitude;
    j["cell_output_amplitude"] = ctl.cycle().outputAmplitude;
    j["step_period_s"] = ctl.stepPeriod();
    j["time_scale_per_s"] = ctl.cycle().period / ctl.stepPeriod();
    j["lambda1"] = ctl.bound().lambda1;
    j["sup_lambda_max"] = ctl.bound().supLambdaMax;
    j["k_min"] = ctl.bound().kMin;
    j["k"] = ctl.couplingGain();
    j["k_above_bound"] = ctl.couplingGain() > ctl.bound().kMin;
    nlohmann::ordered_json imposedJ, lagsJ;
    for (LegId leg : kAllLegs)
        imposedJ[legName(leg)] = imposed[legIndex(leg)];
    j["lags_imposed_deg"] = imposedJ;
    if (auto lags = ctl.phaseMeter().lagsDeg()) {
        double worst = 0;
        for (LegId leg : kAllLegs) {
            // Reported to 0.001 deg; a lag that rounds to 360 is 0.
            double v = std::round((*lags)[legIndex(leg)] * 1000.0) / 1000.0;
            if (v >= 360.0)
                v -= 360.0;
            lagsJ[legName(leg)] = v;
            worst = std::max(worst, std::fabs(wrapDeg180((*lags)[legIndex(leg)] - imposed[legIndex(leg)])));
        }
        result.lagsMeasured = true;
        result.maxLagErrorDeg = worst;
        j["lags_deg"] = lagsJ;
        j["max_lag_error_deg"] = worst;
        j["lag_cycles_averaged"] = ctl.phaseMeter().cyclesToAverage();
    } else {
        j["lags_deg"] = nullptr;
        j["max_lag_error_deg"] = nullptr;
    }
    if (auto period = ctl.phaseMeter().periodS())
        j["step_period_measured_s"] = *period;
    j["warnings"] = ctl.warnings();
    if (!result.lagsMeasured)
        j["warnings"].push_back("run too short to measure lags: need at least " +
                                std::to_string(ctl.phaseMeter().cyclesToAverage() + 1) + " stepping cycles");
    j["files"] = {{"csv", "cpg.csv"}};
}

}  // namespace

CpgExperimentResult runCpgExperiment(const CpgExperimentConfig& cfg, OutputDir& out, const ProgressFn& progress) {
    validate(cfg);
    CpgController ctl(cfg.controller, cfg.seed);

    AtomicFileWriter csv(out.file("cpg.csv"));
    std::ostream& os = csv.stream();
    os.precision(9);
    CsvColumns cols;
    cols.add("t");
    for (int c = 0; c < kCommandCells; ++c)
        cols.add(std::string(commandCellName(c)) + ".x1").add(std::string(commandCellName(c)) + ".x2");
    for (LegId leg : kAllLegs)
        for (const char* j : {".coxa", ".femur", ".tibia"})
            cols.add(legName(leg) + std::string(j));
    os << cols.perLeg("LEG.stance_cmd").header();
    auto writeRow = [&]() {
        os << ctl.time();
        for (int c = 0; c < kCommandCells; ++c)
            os << ',' << ctl.commandState(c).x() << ',' << ctl.commandState(c).y();
        for (const JointCommand& j : ctl.output().joints)
            os << ',' << j.coxa << ',' << j.femur << ',' << j.tibia;
        for (bool s : ctl.output().stance)
            os << ',' << (s ? 1 : 0);
        os << '\n';
    };

    const auto ticks = static_cast<std::int64_t>(std::llround(cfg.durationS / cfg.dtS));
    const auto sampleEvery = std::max<std::int64_t>(1, std::llround(cfg.sampleDtS / cfg.dtS));
    const auto progressEvery = std::max<std::int64_t>(1, ticks / 100);
    const auto wall0 = std::chrono::steady_clock::now();
    writeRow();
    for (std::int64_t i = 1; i <= ticks; ++i) {
        ctl.tick(cfg.dtS);
        if (!ctl.state().allFinite())
            throw std::runtime_error("controller state became non-finite at tick " + std::to_string(i));
        if (i % sampleEvery == 0)
            writeRow();
        if (progress && i % progressEvery == 0)
            progress(double(i) / double(ticks), ctl.time());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    csv.commit();

    CpgExperimentResult result;
    result.csvFile = csv.target().string();
    result.simTimeS = ctl.time();
    result.wallTimeS = wall;
    summarise(ctl, result);
    return result;
}

}  // namespace hexafly
