// The two-layer CNN-CPG controller: the 9-cell command network (top) drives, one way, each
// leg's motor neurons (bottom): a coxa neuron locked to the leg's command cell and, for front
// and middle legs, a double-frequency cell impulsively synchronised to the coxa neuron.
// Primitive functions turn the motor neurons into coxa/femur/tibia commands.
//
// Setters take effect immediately; the owner calls them between ticks (a step boundary).
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/cpg/command_network.h"
#include "core/cpg/controller_config.h"
#include "core/cpg/phase_meter.h"
#include "core/io/state_archive.h"

namespace hexafly {

struct ControllerOutput {
    std::array<JointCommand, kLegCount> joints{};   ///< deg
    std::array<LegAngles, kLegCount> angles{};      ///< leg-plane angles, deg
    std::array<MotorSignals, kLegCount> signals{};  ///< normalised motor-neuron outputs
    std::array<bool, kLegCount> stance{};           ///< commanded stance (yC2 > 0)
};

/// The coupling gain a configuration asks for: its k, or kMargin x k_min when k is unset.
inline double configuredCouplingGain(const ControllerConfig& c, const StabilityBound& bound) {
    return c.k ? *c.k : c.kMargin * bound.kMin;
}

class CpgController {
public:
    static constexpr int kStates = kCommandStates + 2 * kLegCount + 2 * kLegCount;
    using State = Eigen::Matrix<double, kStates, 1>;

    /// Throws std::invalid_argument for unusable parameters (no limit cycle, period <= 0, ...).
    CpgController(const ControllerConfig& config, std::uint64_t seed);

    /// Advances the controller by dt seconds. See the tick order in cpg_controller.cpp.
    void tick(double dt);

    /// Re-draws the initial state from the seed and sets time to 0 (phases and k are kept).
    void reset(std::uint64_t seed);

    // --- commands (apply between ticks) --------------------------------------------------------
    void setPhases(const PhasePair& p);
    void addPhaseIncrement(const PhaseIncrement& inc);
    /// Lag of one leg behind L1 (its tree edge's phase); L1's own edge shifts every leg.
    void setLegLag(LegId leg, double lagDeg);
    void setCouplingGain(double k);
    void setStepPeriod(double seconds);
    /// Disconnects (k_m = 0, the motor neurons run free) or reconnects a leg.
    void setLegConnected(LegId leg, bool connected);
    /// A factor in [-1, 1] on a leg's stride: +1 normally, -1 reverses it (the leg pushes the
    /// body backwards: one side reversed turns the robot on the spot), 0 steps in place. How it
    /// reaches the leg is the StrideChange rule. Throws std::invalid_argument outside [-1, 1].
    void setStrideFactor(LegId leg, double factor);
    /// How a stride factor reaches the primitives (docs/MODEL.md §1).
    void setStrideChange(const StrideChange& rule) { m_strideChange = rule; }

    // --- state ---------------------------------------------------------------------------------
    double time() const { return m_time; }
    std::int64_t tickCount() const { return m_ticks; }
    const ControllerOutput& output() const { return m_output; }
    Vec2 commandState(int cell) const { return m_state.segment<2>(2 * cell); }
    Vec2 coxaNeuronState(LegId leg) const { return m_state.segment<2>(kCoxaOffset + 2 * legIndex(leg)); }
    Vec2 doubleCellState(LegId leg) const { return m_state.segment<2>(kDoubleOffset + 2 * legIndex(leg)); }
    bool hasDoubleCell(LegId leg) const { return legType(leg) != LegType::Hind; }
    /// Size of the last impulsive correction applied to a leg's double-frequency cell.
    double lastImpulseJump(LegId leg) const { return m_lastJump[legIndex(leg)]; }
    /// Number of impulses applied to a leg's double-frequency cell since the last reset.
    std::int64_t impulseCount(LegId leg) const { return m_impulses[legIndex(leg)]; }
    const State& state() const { return m_state; }
    const PhaseMeter& phaseMeter() const { return m_meter; }
    bool legConnected(LegId leg) const { return m_connected[legIndex(leg)]; }
    /// The stride factor the leg walks with now, and the one it is moving to (in swing).
    double strideFactor(LegId leg) const { return m_strideFactor[legIndex(leg)]; }
    double strideTarget(LegId leg) const { return m_strideTarget[legIndex(leg)]; }
    const StrideChange& strideChange() const { return m_strideChange; }

    // --- parameters ----------------------------------------------------------------------------
    PhasePair phases() const { return m_network.phases(); }
    const CommandNetwork& network() const { return m_network; }
    double couplingGain() const { return m_k; }
    double stepPeriod() const { return m_stepPeriod; }
    const StabilityBound& bound() const { return m_bound; }
    const CycleProperties& cycle() const { return m_cycle; }
    const ControllerConfig& config() const { return m_config; }
    /// Human-readable warnings (e.g. k below the stability bound), newest last.
    const std::vector<std::string>& warnings() const { return m_warnings; }

    /// Checkpoint state (io/state_archive.h): the members that change while it runs.
    template <class Ar> void state(Ar& ar) {
        ar(m_template, m_k, m_stepPeriod, m_timeScale, m_state, m_time, m_ticks, m_timeBase, m_tickBase, m_tickDt,
           m_connected, m_strideFactor, m_strideTarget, m_lastJump, m_impulses, m_output, m_meter, m_network,
           m_warnings);
    }

private:
    static constexpr int kCoxaOffset = kCommandStates;
    static constexpr int kDoubleOffset = kCommandStates + 2 * kLegCount;

    void derivative(const State& x, State* dx) const;
    /// The primitives' joint commands; dt > 0 also moves swinging legs' stride factors.
    void computeOutput(double dt);
    void applyImpulse(LegId leg, const Vec2& startState, double h, double fraction);
    void checkCoupling();

    ControllerConfig m_config;
    CycleProperties m_cycle;
    StabilityBound m_bound;
    CommandNetwork m_network;
    Mat2 m_template;
    double m_k = 0;
    double m_stepPeriod = 0;
    double m_timeScale = 0;  ///< 1/tau, model units per second
    State m_state;
    double m_time = 0;
    std::int64_t m_ticks = 0;
    double m_timeBase = 0;        ///< time at the last change of dt
    std::int64_t m_tickBase = 0;  ///< tick count at the last change of dt
    double m_tickDt = 0;
    std::array<bool, kLegCount> m_connected{};
    std::array<double, kLegCount> m_strideFactor{};
    std::array<double, kLegCount> m_strideTarget{};
    StrideChange m_strideChange;
    std::array<double, kLegCount> m_lastJump{};
    std::array<std::int64_t, kLegCount> m_impulses{};
    ControllerOutput m_output;
    PhaseMeter m_meter;
    std::vector<std::string> m_warnings;
};

}  // namespace hexafly
