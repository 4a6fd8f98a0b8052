#include "core/learning/motor_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <nlohmann/json.hpp>

#include "core/cnn/rotation.h"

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
    need(!(p.outputMean && p.localLinear), "a mean output and a local linear map cannot be combined");
    need(!p.outputSlope || (p.outputDim == 2 && p.errorScaledSteps && p.signedSteps && !p.outputMean && !p.localLinear),
         "slope outputs need two outputs and signed error-scaled steps, and no mean or local linear output");
    need(p.blendDeg >= 0 && p.blendDeg <= 180, "blend width must be in [0, 180] deg");
    need(p.blendDeg == 0 || p.inputDim == 5, "blending the outputs needs the phases as input (input_dim 5)");
}

Eigen::Vector2d torusTileCentreDeg(int i, int rows, int cols) {
    return {360.0 * ((i % cols) + 0.5) / cols, 360.0 * ((i / cols) + 0.5) / rows};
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
            const double a2 = 2.0 * kPi * ((i % p.cols) + 0.5) / p.cols;  // torusTileCentreDeg(i), in radians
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
    if (p.outputMean)
        m_outMass.assign(n, 0.0);
    if (p.outputSlope) {
        m_slopeS.assign(n, Eigen::Matrix2d::Zero());
        m_slopeR.assign(n, Eigen::Vector2d::Zero());
    }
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
        const double r = stepError / (m_frozen && m_frozenErrorScale > 0 ? m_frozenErrorScale : m_p.errorScaleBlS);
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

Eigen::Vector2d MotorMap::slope(int i) const {
    if (m_slopeS.empty())
        return Eigen::Vector2d::Zero();
    // Ridge of 1 deg^2: a neuron with one trial takes its direction; steps are 5-40 deg.
    return (m_slopeS[i] + Eigen::Matrix2d::Identity()).ldlt().solve(m_slopeR[i]);
}

void MotorMap::learnSlope(int q, const Vec& step, double speedChange) {
    if (!std::isfinite(speedChange) || step.size() != 2 || step.norm() < 1e-9)
        return;  // nothing measured, or no step to attribute the change to
    const Eigen::Vector2d d = step.head<2>();
    const double length = m_p.stepLengthDeg > 0 ? m_p.stepLengthDeg : m_p.lambdaClipDeg;
    for (int i = 0; i < neurons(); ++i) {
        const double xi = neighbourhood(i, q);
        m_slopeS[i] += xi * d * d.transpose();
        m_slopeR[i] += xi * speedChange * d;
        const Eigen::Vector2d g = slope(i);
        if (g.norm() > 1e-12)
            m_wOut[i] = -(length / g.norm()) * g;  // the step when too fast: down the slope
    }
}

bool MotorMap::learn(const Action& action, const Vec& input, double drf, double speedChange) {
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
        } else if (improve && m_p.outputMean && xi > 0) {  // the running mean of what was rewarded
            m_outMass[i] += xi;
            m_wOut[i] += (xi / m_outMass[i]) * (direction - m_wOut[i]);
        } else if (improve && !m_p.outputMean && !m_p.outputSlope) {  // Eq. 5.12: towards the action
            m_wOut[i] += e * xi * (direction - m_wOut[i]);
        }
        if (!m_p.inputFixed && (improve || m_p.inputAlwaysLearns))  // (after: u above is from the old centre)
            m_wIn[i] += (m_p.inputRate > 0 ? m_p.inputRate : e) * xi * (input - m_wIn[i]);
        if (tried)
            m_a[i] += m_p.etaA * xi * (m_p.aThreshold - m_a[i]);  // Eq. 5.11, on every trial
    }
    if (!tried)
        return false;
    if (m_p.outputSlope)
        learnSlope(q, action.increment, speedChange);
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

}  // namespace hexafly
