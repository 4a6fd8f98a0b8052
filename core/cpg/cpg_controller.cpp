#include "core/cpg/cpg_controller.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/cnn/rotation.h"

namespace hexafly {

namespace {
/// Uniform double in [0, 1) from 53 random bits: identical on every standard library
/// (std::uniform_real_distribution is not specified bit for bit).
double unitUniform(std::mt19937_64& rng) {
    return double(rng() >> 11) * 0x1.0p-53;
}
}  // namespace

CpgController::CpgController(const ControllerConfig& config, std::uint64_t seed)
    : m_config(config), m_cycle(measureFreeCycle(config.cell)), m_bound(computeStabilityBound(config.cell)),
      m_network(config.cell, config.phaseSign), m_template(cellTemplate(config.cell)) {
    if (!(config.motorCoupling >= 0.0) || !std::isfinite(config.motorCoupling))
        throw std::invalid_argument("motor coupling k_m must be a finite value >= 0");
    if (!(config.impulseGain >= 0.0 && config.impulseGain <= 2.0))
        throw std::invalid_argument("impulse gain beta must be in [0, 2]");
    if (!(config.maxModelStep > 0.0 && config.maxModelStep <= 0.1))
        throw std::invalid_argument("maximum RK4 sub-step must be in (0, 0.1] model time units");
    m_network.setPhases(config.phases);
    setStepPeriod(config.stepPeriodS);
    setCouplingGain(configuredCouplingGain(config, m_bound));
    m_connected.fill(true);
    m_strideFactor.fill(1.0);
    m_strideTarget.fill(1.0);
    reset(seed);
}

void CpgController::reset(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const double r = m_config.initialStateRange;
    for (int i = 0; i < kStates; ++i)
        m_state(i) = r * (2.0 * unitUniform(rng) - 1.0);
    for (LegId leg : kAllLegs)
        if (!hasDoubleCell(leg))
            m_state.segment<2>(kDoubleOffset + 2 * legIndex(leg)).setZero();
    m_time = 0;
    m_ticks = 0;
    m_timeBase = 0;
    m_tickBase = 0;
    m_tickDt = 0;
    m_lastJump.fill(0.0);
    m_impulses.fill(0);
    m_meter.reset();
    computeOutput(0.0);
}

void CpgController::setPhases(const PhasePair& p) {
    if (!std::isfinite(p.phi2) || !std::isfinite(p.phi3))
        throw std::invalid_argument("phases must be finite");
    m_network.setPhases(p);
}

void CpgController::addPhaseIncrement(const PhaseIncrement& inc) {
    m_network.setPhases(applyIncrement(m_network.phases(), inc));
}

void CpgController::setLegLag(LegId leg, double lagDeg) {
    if (!std::isfinite(lagDeg))
        throw std::invalid_argument("leg lag must be finite");
    m_network.setEdgePhase(edgeOfLeg(leg), lagDeg);
}

void CpgController::setCouplingGain(double k) {
    if (!std::isfinite(k) || k <= 0.0)
        throw std::invalid_argument("coupling gain k must be a finite value > 0");
    m_k = k;
    checkCoupling();
}

void CpgController::checkCoupling() {
    if (m_k <= m_bound.kMin) {
        std::ostringstream s;
        s << "coupling gain k = " << m_k << " is below the stability bound k_min = " << m_bound.kMin
          << " (Eq. 5.8): phase locking is not guaranteed";
        m_warnings.push_back(s.str());
    }
}

void CpgController::setStepPeriod(double seconds) {
    if (!std::isfinite(seconds) || seconds <= 0.0)
        throw std::invalid_argument("stepping period must be a finite value > 0 s");
    m_stepPeriod = seconds;
    m_timeScale = m_cycle.period / seconds;
}

void CpgController::setLegConnected(LegId leg, bool connected) {
    m_connected[legIndex(leg)] = connected;
}

void CpgController::setStrideFactor(LegId leg, double factor) {
    if (!(factor >= -1.0 && factor <= 1.0))
        throw std::invalid_argument("stride factor must be in [-1, 1]");
    m_strideTarget[legIndex(leg)] = factor;
    if (!m_strideChange.inSwing)
        m_strideFactor[legIndex(leg)] = factor;
}

void CpgController::derivative(const State& x, State* dx) const {
    // Command network (model time), then scaled to seconds below.
    CommandNetwork::State cmdDot;
    m_network.derivative(x.head<kCommandStates>(), m_k, &cmdDot);
    dx->head<kCommandStates>() = cmdDot;
    const CellParams& cell = m_config.cell;
    for (LegId leg : kAllLegs) {
        const int j = legIndex(leg);
        const Vec2 xc = x.segment<2>(kCoxaOffset + 2 * j);
        Vec2 fc = cellField(cell, m_template, xc);
        if (m_connected[j])  // one-way diffusive coupling, phase 0, from the leg's command cell
            fc += m_config.motorCoupling * (x.segment<2>(2 * commandCellOfLeg(leg)) - xc);
        dx->segment<2>(kCoxaOffset + 2 * j) = fc;
        if (hasDoubleCell(leg))  // free cell at twice the frequency
            dx->segment<2>(kDoubleOffset + 2 * j) =
                2.0 * cellField(cell, m_template, x.segment<2>(kDoubleOffset + 2 * j));
        else
            dx->segment<2>(kDoubleOffset + 2 * j).setZero();
    }
    *dx *= m_timeScale;
}

// One controller tick, in this order:
//   1. split dt into n equal RK4 sub-steps no longer than maxModelStep model units;
//   2. per sub-step: one RK4 step of the whole state (command net + every leg's neurons,
//      integrated together because the legs read the command cells continuously);
//      then the impulsive synchronisation: wherever a coxa neuron's x2 changed sign during
//      the sub-step, its double-frequency cell jumps x_D += beta (p* - x_D) at the
//      interpolated crossing instant (applyImpulse);
//   3. the phase meter reads the command cells' x1 of the six leg cells;
//   4. the primitives turn the motor neurons into joint commands and commanded stance.
// Commands (phases, k, period, connections) are applied by the setters before a tick starts.
void CpgController::tick(double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt))
        throw std::invalid_argument("controller tick dt must be a finite value > 0 s");
    const int n = std::max(1, int(std::ceil(dt * m_timeScale / m_config.maxModelStep - 1e-9)));
    const double h = dt / n;
    State k1, k2, k3, k4;
    for (int s = 0; s < n; ++s) {
        const State x0 = m_state;
        derivative(x0, &k1);
        derivative(x0 + 0.5 * h * k1, &k2);
        derivative(x0 + 0.5 * h * k2, &k3);
        derivative(x0 + h * k3, &k4);
        m_state = x0 + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        for (LegId leg : kAllLegs) {
            if (!hasDoubleCell(leg))
                continue;
            const int j = legIndex(leg);
            const double before = x0(kCoxaOffset + 2 * j + 1);
            const double after = m_state(kCoxaOffset + 2 * j + 1);
            if ((before < 0.0) != (after < 0.0))
                applyImpulse(leg, x0.segment<2>(kDoubleOffset + 2 * j), h, before / (before - after));
        }
    }
    // Time is derived from the integer tick count (no drift from summing dt).
    if (dt != m_tickDt) {
        m_timeBase = m_time;
        m_tickBase = m_ticks;
        m_tickDt = dt;
    }
    ++m_ticks;
    m_time = m_timeBase + double(m_ticks - m_tickBase) * dt;
    std::array<double, kLegCount> x1{};
    for (LegId leg : kAllLegs)
        x1[legIndex(leg)] = m_state(2 * commandCellOfLeg(leg));
    m_meter.update(m_time, x1);
    computeOutput(dt);
}

// The double-frequency cell is a free cell (nothing feeds it but the impulses), so the impulse
// can be placed at the interpolated crossing instant: integrate the cell from the sub-step's
// start to the crossing, jump, and integrate the rest of the sub-step.
void CpgController::applyImpulse(LegId leg, const Vec2& startState, double h, double fraction) {
    const int j = legIndex(leg);
    const CellParams& cell = m_config.cell;
    const double rate = 2.0 * m_timeScale;
    auto rk4 = [&](Vec2 x, double step) {
        if (step <= 0.0)
            return x;
        const Vec2 k1 = rate * cellField(cell, m_template, x);
        const Vec2 k2 = rate * cellField(cell, m_template, x + 0.5 * step * k1);
        const Vec2 k3 = rate * cellField(cell, m_template, x + 0.5 * step * k2);
        const Vec2 k4 = rate * cellField(cell, m_template, x + step * k3);
        return Vec2(x + (step / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
    };
    const Vec2 atCrossing = rk4(startState, fraction * h);
    const Vec2 jump = m_config.impulseGain * (m_cycle.pStar - atCrossing);
    m_state.segment<2>(kDoubleOffset + 2 * j) = rk4(atCrossing + jump, (1.0 - fraction) * h);
    m_lastJump[j] = jump.norm();
    ++m_impulses[j];
}

// A stride factor that changes in swing moves at the rate that takes it across its whole range
// (2) in three quarters of the leg's swing, so a new factor is reached before the touchdown of
// the first swing that begins after it was set, and no stance foot is moved by it.
void CpgController::computeOutput(double dt) {
    const double y = m_cycle.outputAmplitude;
    const CellOutput out = m_config.cell.output;
    for (LegId leg : kAllLegs) {
        const int j = legIndex(leg);
        MotorSignals s;
        s.c1 = cellOutput(out, m_state(kCoxaOffset + 2 * j)) / y;
        s.c2 = cellOutput(out, m_state(kCoxaOffset + 2 * j + 1)) / y;
        s.d1 = hasDoubleCell(leg) ? cellOutput(out, m_state(kDoubleOffset + 2 * j)) / y : 0.0;
        const LegPrimitive& prim = m_config.primitives[int(legType(leg))];
        double& f = m_strideFactor[j];
        if (dt > 0.0 && f != m_strideTarget[j] && swingLift(prim, s) > 0.0) {
            const double swingS = m_stepPeriod * (kPi - 2.0 * std::asin(prim.swingGate)) / (2.0 * kPi);
            const double move = 2.0 * dt / (0.75 * swingS);
            f = std::fabs(m_strideTarget[j] - f) <= move ? m_strideTarget[j]
                                                         : f + std::copysign(move, m_strideTarget[j] - f);
        }
        const LegAngles a = evaluatePrimitive(prim, s, f, m_strideChange.wholeLeg);
        m_output.signals[j] = s;
        m_output.angles[j] = a;
        m_output.joints[j] = toJointCommand(a);
        m_output.stance[j] = commandedStance(prim, s);
    }
}

}  // namespace hexafly
