#include "learning/motor_map.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "params/param.h"
#include "cnn/rotation.h"
#include "io/atomic_file.h"
#include "io/text_file.h"

namespace hexafly {

namespace {
double unitUniform(std::mt19937_64& rng) {
    return double(rng() >> 11) * 0x1.0p-53;
}

void need(bool ok, const std::string& what) {
    if (!ok)
        throw std::invalid_argument("motor map: " + what);
}
}  // namespace

void validateMotorMapParams(const MotorMapParams& p) {
    need(p.rows >= 1 && p.cols >= 1 && p.rows <= 400 && p.cols <= 400 && p.rows * p.cols <= 400,
         "lattice must have 1..400 neurons");
    need(p.inputDim >= 1 && p.inputDim <= 8, "input dimension must be in [1, 8]");
    need(p.outputDim >= 1 && p.outputDim <= 8, "output dimension must be in [1, 8]");
    need(p.lambdaSigmaDeg >= 0 && p.lambdaClipDeg >= 0, "exploration sigma and clip must be >= 0");
    need(p.errorScaleBlS > 0 && p.errorScaleBlS <= 10, "error scale must be in (0, 10] BL/s");
    need(p.toleranceBlS >= 0 && p.toleranceBlS <= 1, "tolerance must be in [0, 1] BL/s");
    need(p.stepLengthDeg >= 0 && p.stepLengthDeg <= 180, "step length must be in [0, 180] deg");
    need(p.confirmWindows >= 1 && p.confirmWindows <= 10, "confirm windows must be in [1, 10]");
    need(p.stallWindows >= 0 && p.stallWindows <= 1000, "stall windows must be in [0, 1000]");
    need(p.etaFloor >= 0 && p.etaAmp >= 0 && p.etaFloor + p.etaAmp <= 1 && p.etaRate >= 0,
         "learning rate must stay in [0, 1] (eta_floor + eta_amp <= 1)");
    need(p.inputRate >= 0 && p.inputRate <= 1, "input rate must be in [0, 1] (0: eta(t))");
    need(p.rho > 0 && p.rho <= 1 && p.etaA >= 0 && p.etaA <= 1, "rho in (0, 1] and eta_a in [0, 1]");
    need(p.sigma > 0, "neighbourhood sigma must be > 0");
    need(p.aInit >= 0 && p.aThreshold >= 0, "search amplitudes must be >= 0");
    need(!p.localLinear || (p.inputDim == 5 && p.outputDim == 2),
         "a local linear map needs the phases as input (input_dim 5) and two outputs");
    need(p.blendDeg >= 0 && p.blendDeg <= 180, "blend width must be in [0, 180] deg");
    need(p.blendDeg == 0 || p.inputDim == 5, "blending the outputs needs the phases as input (input_dim 5)");
}

MotorMap::MotorMap(const MotorMapParams& p, std::uint64_t seed) : m_p(p), m_rng(seed) {
    validateMotorMapParams(p);
    const int n = neurons();
    for (int i = 0; i < n; ++i) {
        Vec in(p.inputDim), out(p.outputDim);
        for (int k = 0; k < p.inputDim; ++k)
            in(k) = p.wInInitRange * (2.0 * unitUniform(m_rng) - 1.0);
        for (int k = 0; k < p.outputDim; ++k)
            out(k) = p.wOutInitRangeDeg * (2.0 * unitUniform(m_rng) - 1.0);
        if (tilesTheTorus()) {  // neuron (row, col) at (phi2, phi3) of its tile
            in(0) = 0.0;        // the same error for all: where the robot is picks the winner (until inputs learn)
            const double a2 = 2.0 * kPi * ((i % p.cols) + 0.5) / p.cols;
            const double a3 = 2.0 * kPi * ((i / p.cols) + 0.5) / p.rows;
            in.tail<4>() << std::cos(a2), std::sin(a2), std::cos(a3), std::sin(a3);
            in.tail<4>() *= p.tiledAngleRadius;
        }
        m_wIn.push_back(in);
        m_wOut.push_back(out);
    }
    m_a.assign(n, p.aInit);
    m_b.assign(n, p.bInit);
    m_wins.assign(n, 0);
    if (p.localLinear)
        m_jac.assign(n, Eigen::Matrix2d::Zero());  // a fresh local map starts as the constant one
}

Eigen::Vector2d MotorMap::phaseOffset(int i, const Vec& input) const {
    if (!m_p.localLinear || input.size() != 5)
        return Eigen::Vector2d::Zero();
    return phaseOffsetDeg(i, input) / kLocalOffsetUnitDeg;
}

Eigen::Vector2d MotorMap::phaseOffsetDeg(int i, const Vec& input) const {
    if (input.size() != 5 || m_p.inputDim != 5)
        return Eigen::Vector2d::Zero();
    const Vec& c = m_wIn[i];
    auto offset = [](double y, double x, double cy, double cx) {
        const double d = std::remainder(std::atan2(y, x) - std::atan2(cy, cx), 2.0 * kPi);  // [-pi, pi]
        return d * 180.0 / kPi;
    };
    return {offset(input(2), input(1), c(2), c(1)), offset(input(4), input(3), c(4), c(3))};
}

MotorMap::Vec MotorMap::output(int i, const Vec& input) const {
    return m_p.localLinear ? outputAt(i, phaseOffsetDeg(i, input)) : m_wOut[i];
}

MotorMap::Vec MotorMap::outputAt(int i, const Eigen::Vector2d& offsetDeg) const {
    if (!m_p.localLinear)
        return m_wOut[i];
    return m_wOut[i] + m_jac[i] * (offsetDeg / kLocalOffsetUnitDeg);
}

MotorMap::Vec MotorMap::blendedOutput(int winner, const Vec& input) const {
    if (m_p.blendDeg <= 0 || m_p.inputDim != 5)
        return output(winner, input);
    Vec sum = Vec::Zero(m_p.outputDim);
    double weights = 0.0;
    for (int i = 0; i < neurons(); ++i) {
        const Eigen::Vector2d d = phaseOffsetDeg(i, input);
        const double g = std::exp(-d.squaredNorm() / (2.0 * m_p.blendDeg * m_p.blendDeg));
        sum += g * outputAt(i, d);
        weights += g;
    }
    return weights > 1e-300 ? Vec(sum / weights) : output(winner, input);
}

void MotorMap::setJacobian(int i, const Eigen::Matrix2d& a) {
    if (!m_p.localLinear)
        throw std::invalid_argument("motor map: only a local linear map has Jacobians");
    m_jac.at(std::size_t(i)) = a;
}

double MotorMap::gaussian() {
    // Box-Muller on the map's own generator (bit-identical across standard libraries).
    const double u1 = 1.0 - unitUniform(m_rng), u2 = unitUniform(m_rng);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

int MotorMap::winner(const Vec& input) const {
    if (input.size() != m_p.inputDim)
        throw std::invalid_argument("motor map: input has " + std::to_string(input.size()) + " components, expected " +
                                    std::to_string(m_p.inputDim));
    int best = 0;
    double bestD = (input - m_wIn[0]).squaredNorm();
    for (int i = 1; i < neurons(); ++i) {
        const double d = (input - m_wIn[i]).squaredNorm();
        if (d < bestD) {
            bestD = d;
            best = i;
        }
    }
    return best;
}

MotorMap::Action MotorMap::propose(const Vec& input, double stepError) {
    Action act;
    act.winner = winner(input);
    act.lambda = Vec::Zero(m_p.outputDim);
    if (!m_frozen || m_searchWhenFrozen)
        for (int k = 0; k < m_p.outputDim; ++k)
            act.lambda(k) = std::clamp(m_p.lambdaSigmaDeg * gaussian(), -m_p.lambdaClipDeg, m_p.lambdaClipDeg);
    act.increment = blendedOutput(act.winner, input) + m_a[act.winner] * act.lambda;
    if (m_p.errorScaledSteps) {
        const double r = stepError / m_p.errorScaleBlS;
        act.scale = m_p.signedSteps ? std::clamp(r, -1.0, 1.0) : std::min(1.0, std::fabs(r));
        if (std::fabs(stepError) < m_p.toleranceBlS)
            act.scale = 0.0;  // within tolerance: no step, nothing tried
        const double length = act.increment.norm();
        if (m_p.stepLengthDeg > 0 && length > 1e-9)
            act.increment *= m_p.stepLengthDeg / length;  // a direction; the error sets the step
        act.increment *= act.scale;
    }
    return act;
}

double MotorMap::eta(double t) const {
    return m_p.etaFloor + m_p.etaAmp * std::exp(-m_p.etaRate * t);
}

double MotorMap::neighbourhood(int i, int q) const {
    double dr = std::fabs(double(i / m_p.cols - q / m_p.cols)), dc = std::fabs(double(i % m_p.cols - q % m_p.cols));
    if (tilesTheTorus()) {  // the tiling's neighbourhood wraps round the torus with it
        dr = std::min(dr, double(m_p.rows) - dr);
        dc = std::min(dc, double(m_p.cols) - dc);
    }
    return std::exp(-(dr * dr + dc * dc) / (2.0 * m_p.sigma * m_p.sigma));
}

bool MotorMap::learn(const Action& action, const Vec& input, double drf) {
    if (m_frozen)
        return false;
    const int q = action.winner;
    if (q < 0 || q >= neurons())
        throw std::invalid_argument("motor map: action has no valid winner");
    ++m_wins[q];
    const double e = eta(m_p.perNeuronTime ? double(m_wins[q] - 1) : double(m_t));
    // A step of scale 0 (error within tolerance) tried nothing: only an input was seen.
    const bool tried = !(m_p.errorScaledSteps && action.scale == 0.0);
    const bool improve = tried && drf > (m_p.strictImprovement ? std::max(m_b[q], 0.0) : m_b[q]);
    // The map learns the unscaled direction of what was tried.
    const Vec direction = std::fabs(action.scale) > 1e-9 ? Vec(action.increment / action.scale) : action.increment;
    for (int i = 0; i < neurons(); ++i) {
        const double xi = neighbourhood(i, q);
        if (improve && m_p.localLinear) {  // NLMS on (1, u): w_out + A u moves towards the action
            const Eigen::Vector2d u = phaseOffset(i, input);
            const Eigen::Vector2d r = direction - output(i, input);
            const double k = e * xi / (1.0 + u.squaredNorm());
            m_wOut[i] += k * r;
            m_jac[i] += k * r * u.transpose();
        } else if (improve) {  // Eq. 5.12: winner and neighbourhood move towards the input and the action
            m_wOut[i] += e * xi * (direction - m_wOut[i]);
        }
        if (!m_p.inputFixed && (improve || m_p.inputAlwaysLearns))  // (after: u above is from the old centre)
            m_wIn[i] += (m_p.inputRate > 0 ? m_p.inputRate : e) * xi * (input - m_wIn[i]);
        if (tried)
            m_a[i] += m_p.etaA * xi * (m_p.aThreshold - m_a[i]);  // Eq. 5.11, on every trial
    }
    if (!tried)
        return false;
    m_b[q] += m_p.rho * (drf - m_b[q]);  // Eq. 5.10, every time q wins
    ++m_t;
    return improve;
}

void MotorMap::setWeights(int i, const Vec& wIn, const Vec& wOut) {
    if (wIn.size() != m_p.inputDim || wOut.size() != m_p.outputDim)
        throw std::invalid_argument("motor map: weight sizes do not match the map");
    m_wIn[i] = wIn;
    m_wOut[i] = wOut;
}

void MotorMap::save(const std::string& file) const {
    nlohmann::ordered_json j;
    j["format"] = "hexafly-motor-map";
    j["version"] = 1;
    const MotorMapParams& p = m_p;
    j["params"] = {{"rows", p.rows},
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
        j["params"]["stall_windows"] = p.stallWindows;
    if (p.fallFailsTrial)  // (the same)
        j["params"]["fall_fails_trial"] = true;
    if (p.localLinear)  // (the same)
        j["params"]["local_linear"] = true;
    if (p.blendDeg > 0)  // (the same)
        j["params"]["blend_deg"] = p.blendDeg;
    j["learning_steps"] = m_t;
    auto& ns = j["neurons"] = nlohmann::ordered_json::array();
    for (int i = 0; i < neurons(); ++i) {
        ns.push_back({{"w_in", std::vector<double>(m_wIn[i].data(), m_wIn[i].data() + m_wIn[i].size())},
                      {"w_out", std::vector<double>(m_wOut[i].data(), m_wOut[i].data() + m_wOut[i].size())},
                      {"a", m_a[i]},
                      {"b", m_b[i]},
                      {"wins", m_wins[i]}});
        if (p.localLinear) {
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
        const auto& q = j.at("params");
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
        p.tiledAngleRadius = q.value("tiled_angle_radius", p.tiledAngleRadius);
        p.stepLengthDeg = q.value("step_length_deg", p.stepLengthDeg);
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

void MotorMap::checkLoadedState() const {
    const std::size_t n = std::size_t(neurons());
    bool ok = m_wIn.size() == n && m_wOut.size() == n && m_a.size() == n && m_b.size() == n && m_wins.size() == n;
    for (std::size_t i = 0; ok && i < n; ++i)
        ok = m_wIn[i].size() == m_p.inputDim && m_wOut[i].size() == 2 && m_wIn[i].allFinite() && m_wOut[i].allFinite();
    ok = ok && (m_p.localLinear ? m_jac.size() == n : m_jac.empty());
    for (std::size_t i = 0; ok && i < m_jac.size(); ++i)
        ok = m_jac[i].allFinite();
    if (!ok)
        throw CheckpointError("the saved state holds a Motor Map of another shape");
}

void MotorMap::checkAction(const Action& a) const {
    if (a.winner < -1 || a.winner >= neurons() || (a.increment.size() != 0 && a.increment.size() != 2) ||
        (a.lambda.size() != 0 && a.lambda.size() != 2))
        throw CheckpointError("the saved state holds an action this Motor Map cannot take");
}

}  // namespace hexafly
