// The Motor Map's file (docs/FORMATS.md "Motor Map"), its parsing with messages naming the
// file and field, and the checks of a checkpoint's map state.
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/io/atomic_file.h"
#include "core/io/text_file.h"
#include "core/learning/motor_map.h"
#include "core/params/param.h"

namespace hexafly {

namespace {
nlohmann::ordered_json paramsToJson(const MotorMapParams& p) {
    nlohmann::ordered_json q = {{"rows", p.rows},
                                {"cols", p.cols},
                                {"input_dim", p.inputDim},
                                {"output_dim", p.outputDim},
                                {"lambda_sigma_deg", p.lambdaSigmaDeg},
                                {"lambda_clip_deg", p.lambdaClipDeg},
                                {"eta_floor", p.etaFloor},
                                {"eta_amp", p.etaAmp},
                                {"eta_rate", p.etaRate},
                                {"a_init", p.aInit},
                                {"b_init", p.bInit},
                                {"a_threshold", p.aThreshold},
                                {"rho", p.rho},
                                {"eta_a", p.etaA},
                                {"sigma", p.sigma},
                                {"per_neuron_time", p.perNeuronTime},
                                {"strict_improvement", p.strictImprovement},
                                {"error_scaled_steps", p.errorScaledSteps},
                                {"error_scale_bl_s", p.errorScaleBlS},
                                {"signed_steps", p.signedSteps},
                                {"tolerance_bl_s", p.toleranceBlS},
                                {"input_always_learns", p.inputAlwaysLearns},
                                {"input_fixed", p.inputFixed},
                                {"input_rate", p.inputRate},
                                {"confirm_windows", p.confirmWindows},
                                {"tiled_angle_radius", p.tiledAngleRadius},
                                {"step_length_deg", p.stepLengthDeg}};
    if (p.stallWindows > 0)  // (written only when set: the paper's protocol's files stay as they were)
        q["stall_windows"] = p.stallWindows;
    if (p.fallFailsTrial)  // (the same)
        q["fall_fails_trial"] = true;
    if (p.localLinear)  // (the same)
        q["local_linear"] = true;
    if (p.blendDeg > 0)  // (the same)
        q["blend_deg"] = p.blendDeg;
    if (p.outputMean)  // (the same)
        q["output_mean"] = true;
    if (p.outputSlope)  // (the same)
        q["output_slope"] = true;
    return q;
}

MotorMapParams paramsFromJson(const nlohmann::json& q) {
    MotorMapParams p;
    p.rows = q.at("rows").get<int>();
    p.cols = q.at("cols").get<int>();
    p.inputDim = q.at("input_dim").get<int>();
    p.outputDim = q.at("output_dim").get<int>();
    p.lambdaSigmaDeg = q.value("lambda_sigma_deg", p.lambdaSigmaDeg);
    p.lambdaClipDeg = q.value("lambda_clip_deg", p.lambdaClipDeg);
    p.etaFloor = q.value("eta_floor", p.etaFloor);
    p.etaAmp = q.value("eta_amp", p.etaAmp);
    p.etaRate = q.value("eta_rate", p.etaRate);
    p.aInit = q.value("a_init", p.aInit);
    p.bInit = q.value("b_init", p.bInit);
    p.aThreshold = q.value("a_threshold", p.aThreshold);
    p.rho = q.value("rho", p.rho);
    p.etaA = q.value("eta_a", p.etaA);
    p.sigma = q.value("sigma", p.sigma);
    p.perNeuronTime = q.value("per_neuron_time", p.perNeuronTime);
    p.strictImprovement = q.value("strict_improvement", p.strictImprovement);
    p.errorScaledSteps = q.value("error_scaled_steps", p.errorScaledSteps);
    p.errorScaleBlS = q.value("error_scale_bl_s", p.errorScaleBlS);
    p.signedSteps = q.value("signed_steps", p.signedSteps);
    p.toleranceBlS = q.value("tolerance_bl_s", p.toleranceBlS);
    p.inputAlwaysLearns = q.value("input_always_learns", p.inputAlwaysLearns);
    p.inputFixed = q.value("input_fixed", p.inputFixed);
    p.inputRate = q.value("input_rate", p.inputRate);
    p.confirmWindows = q.value("confirm_windows", p.confirmWindows);
    p.stallWindows = q.value("stall_windows", p.stallWindows);
    p.fallFailsTrial = q.value("fall_fails_trial", p.fallFailsTrial);
    p.localLinear = q.value("local_linear", p.localLinear);
    p.blendDeg = q.value("blend_deg", p.blendDeg);
    p.outputMean = q.value("output_mean", p.outputMean);
    p.outputSlope = q.value("output_slope", p.outputSlope);
    p.tiledAngleRadius = q.value("tiled_angle_radius", p.tiledAngleRadius);
    p.stepLengthDeg = q.value("step_length_deg", p.stepLengthDeg);
    return p;
}
}  // namespace

void MotorMap::save(const std::string& file) const {
    nlohmann::ordered_json j;
    j["format"] = "hexafly-motor-map";
    j["version"] = 1;
    j["params"] = paramsToJson(m_p);
    j["learning_steps"] = m_t;
    auto& ns = j["neurons"] = nlohmann::ordered_json::array();
    for (int i = 0; i < neurons(); ++i) {
        ns.push_back({{"w_in", std::vector<double>(m_wIn[i].data(), m_wIn[i].data() + m_wIn[i].size())},
                      {"w_out", std::vector<double>(m_wOut[i].data(), m_wOut[i].data() + m_wOut[i].size())},
                      {"a", m_a[i]},
                      {"b", m_b[i]},
                      {"wins", m_wins[i]}});
        if (m_p.outputMean)
            ns.back()["output_mass"] = m_outMass[std::size_t(i)];
        if (m_p.outputSlope) {
            const Eigen::Matrix2d& a = m_slopeS[std::size_t(i)];
            const Eigen::Vector2d& r = m_slopeR[std::size_t(i)];
            ns.back()["slope_moments"] = {a(0, 0), a(0, 1), a(1, 1), r(0), r(1)};
        }
        if (m_p.localLinear) {
            const Eigen::Matrix2d& a = m_jac[std::size_t(i)];
            ns.back()["jacobian"] = {a(0, 0), a(0, 1), a(1, 0), a(1, 1)};
        }
    }
    writeFileAtomically(file, jsonText(j, 2) + "\n");
}

MotorMap MotorMap::load(const std::string& file) {
    const std::string text = readTextFileOr<MotorMapFileError>(file, "Motor Map");
    return parse(text, file);
}

MotorMap MotorMap::parse(const std::string& text, const std::string& file) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
        throw MotorMapFileError(file + ": not valid JSON (" + std::string(e.what()) + ")");
    }
    try {
        return fromJson(j, file);
    } catch (const MotorMapFileError&) {
        throw;
    } catch (const std::exception& e) {  // a wrong type anywhere (a string where a weight belongs)
        throw MotorMapFileError(file + ": " + e.what());
    }
}

MotorMap MotorMap::fromJson(const nlohmann::json& j, const std::string& file) {
    auto fail = [&](const std::string& what) -> void { throw MotorMapFileError(file + ": " + what); };
    if (!j.is_object() || j.value("format", nlohmann::json()) != "hexafly-motor-map")
        fail("not a hexafly motor map (field 'format' must be \"hexafly-motor-map\")");
    if (j.value("version", 0) != 1)
        fail("unsupported motor map version " + jsonText(j.value("version", nlohmann::json(nullptr))) +
             " (this build reads 1)");
    MotorMapParams p;
    try {
        p = paramsFromJson(j.at("params"));
    } catch (const nlohmann::json::exception& e) {
        fail("bad 'params': " + std::string(e.what()));
    }
    try {
        validateMotorMapParams(p);  // before anything is allocated for rows x cols neurons
    } catch (const std::invalid_argument& e) {
        fail(std::string("bad 'params': ") + e.what());
    }
    MotorMap m(p, 0);
    try {
        const auto& ns = j.at("neurons");
        if (!ns.is_array() || int(ns.size()) != m.neurons())
            fail("'neurons' must list " + std::to_string(m.neurons()) + " neurons (rows x cols)");
        for (int i = 0; i < m.neurons(); ++i) {
            const auto wi = ns[i].at("w_in").get<std::vector<double>>();
            const auto wo = ns[i].at("w_out").get<std::vector<double>>();
            if (int(wi.size()) != p.inputDim || int(wo.size()) != p.outputDim)
                fail("neuron " + std::to_string(i) + ": w_in/w_out sizes do not match input_dim/output_dim");
            for (double v : wi)
                if (!std::isfinite(v))
                    fail("neuron " + std::to_string(i) + ": non-finite weight");
            for (double v : wo)
                if (!std::isfinite(v))
                    fail("neuron " + std::to_string(i) + ": non-finite weight");
            m.m_wIn[i] = Eigen::Map<const Vec>(wi.data(), Eigen::Index(wi.size()));
            m.m_wOut[i] = Eigen::Map<const Vec>(wo.data(), Eigen::Index(wo.size()));
            m.m_a[i] = ns[i].at("a").get<double>();
            m.m_b[i] = ns[i].at("b").get<double>();
            if (!std::isfinite(m.m_a[i]) || !std::isfinite(m.m_b[i]) || m.m_a[i] < 0)
                fail("neuron " + std::to_string(i) + ": 'a' must be finite and >= 0, 'b' finite");
            m.m_wins[i] = ns[i].value("wins", 0);
            if (p.outputMean) {  // (absent: 0, no rewarded trial yet)
                const double mass = ns[i].value("output_mass", 0.0);
                if (!std::isfinite(mass) || mass < 0)
                    fail("neuron " + std::to_string(i) + ": 'output_mass' must be finite and >= 0");
                m.m_outMass[std::size_t(i)] = mass;
            }
            if (p.outputSlope && ns[i].contains("slope_moments"))  // (absent: no trial yet)
                m.readSlopeMoments(i, ns[i].at("slope_moments").get<std::vector<double>>(), file);
            if (p.localLinear && ns[i].contains("jacobian")) {  // (absent: zero, the constant map)
                const auto a = ns[i].at("jacobian").get<std::vector<double>>();
                if (a.size() != 4 || !std::all_of(a.begin(), a.end(), [](double v) { return std::isfinite(v); }))
                    fail("neuron " + std::to_string(i) + ": 'jacobian' must be 4 finite numbers (row-major 2 x 2)");
                m.m_jac[std::size_t(i)] << a[0], a[1], a[2], a[3];
            }
        }
        m.m_t = j.value("learning_steps", std::int64_t(0));
    } catch (const nlohmann::json::exception& e) {
        fail(std::string("bad neuron data: ") + e.what());
    } catch (const std::invalid_argument& e) {
        fail(e.what());
    }
    return m;
}

void MotorMap::readSlopeMoments(int i, const std::vector<double>& v, const std::string& file) {
    const bool finite = std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    // S is a sum of xi d d^T: symmetric, its diagonal and determinant >= 0.
    if (v.size() != 5 || !finite || v[0] < 0 || v[2] < 0 || v[0] * v[2] - v[1] * v[1] < -1e-9 * (1 + v[0] * v[2]))
        throw MotorMapFileError(file + ": neuron " + std::to_string(i) +
                                ": 'slope_moments' must be 5 finite numbers (Sxx, Sxy, Syy, rx, ry; S positive "
                                "semi-definite)");
    m_slopeS[std::size_t(i)] << v[0], v[1], v[1], v[2];
    m_slopeR[std::size_t(i)] << v[3], v[4];
}

void MotorMap::checkLoadedState() const {
    const std::size_t n = std::size_t(neurons());
    bool ok = m_wIn.size() == n && m_wOut.size() == n && m_a.size() == n && m_b.size() == n && m_wins.size() == n;
    for (std::size_t i = 0; ok && i < n; ++i)
        ok = m_wIn[i].size() == m_p.inputDim && m_wOut[i].size() == 2 && m_wIn[i].allFinite() && m_wOut[i].allFinite();
    ok = ok && (m_p.localLinear ? m_jac.size() == n : m_jac.empty());
    for (std::size_t i = 0; ok && i < m_jac.size(); ++i)
        ok = m_jac[i].allFinite();
    ok = ok && (m_p.outputMean ? m_outMass.size() == n : m_outMass.empty());
    ok = ok && (m_p.outputSlope ? m_slopeS.size() == n && m_slopeR.size() == n : m_slopeS.empty() && m_slopeR.empty());
    for (std::size_t i = 0; ok && i < m_slopeS.size(); ++i)
        ok = m_slopeS[i].allFinite() && m_slopeR[i].allFinite();
    for (std::size_t i = 0; ok && i < m_outMass.size(); ++i)
        ok = std::isfinite(m_outMass[i]) && m_outMass[i] >= 0;
    if (!ok)
        throw CheckpointError("the saved state holds a Motor Map of another shape");
}

void MotorMap::checkAction(const Action& a) const {
    if (a.winner < -1 || a.winner >= neurons() || (a.increment.size() != 0 && a.increment.size() != 2) ||
        (a.lambda.size() != 0 && a.lambda.size() != 2))
        throw CheckpointError("the saved state holds an action this Motor Map cannot take");
}

}  // namespace hexafly
