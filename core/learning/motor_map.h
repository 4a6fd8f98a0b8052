// The Motor Map (paper §5.3, Eqs. 5.9-5.12, Table 5.2; docs/MODEL.md §6): a Kohonen lattice whose
// neurons carry input weights (the speed-error pattern they stand for) and output weights
// (the phase increments they propose). Learning is reward-gated: a neighbourhood moves
// towards the input and the tried action only when the reward improved by more than the
// winner's running expectation b.
#pragma once

#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/io/state_archive.h"

namespace hexafly {

struct MotorMapParams {
    int rows = 3, cols = 3;        ///< lattice size [paper: 3x3]
    int inputDim = 1;              ///< input vector size (1: speed error e in BL/s)
    int outputDim = 2;             ///< increments of (phi2, phi3), deg
    double lambdaSigmaDeg = 20.0;  ///< exploration noise: N(0, sigma^2) per component [hexafly's, the paper is silent]
    double lambdaClipDeg = 40.0;   ///< ... clipped to +-40 [paper Table 5.2]
    double etaFloor = 0.2;         ///< eta = etaFloor + etaAmp exp(-etaRate t) [Eq. 5.12]
    double etaAmp = 0.8;
    double etaRate = 0.6;
    double aInit = 0.8;              ///< initial search amplitude a_q [paper]
    double bInit = 0.0;              ///< initial expected reward increase b_q [paper]
    double aThreshold = 0.2;         ///< floor of the search amplitude, the "a" of Eq. 5.11 [paper]
    double rho = 0.1;                ///< b update rate, Eq. 5.10 [hexafly's, the paper is silent]
    double etaA = 0.05;              ///< a update rate, Eq. 5.11 [hexafly's, the paper is silent]
    double sigma = 0.5;              ///< neighbourhood width, lattice units [hexafly's, the paper is silent]
    double wInInitRange = 0.4;       ///< w_in ~ U(-r, r) [BL/s; hexafly's, the paper is silent]
    double wOutInitRangeDeg = 10.0;  ///< w_out ~ U(-r, r) deg [hexafly's, the paper is silent]
    bool perNeuronTime = false;      ///< t of Eq. 5.12: global learning steps (false) or the winner's wins
    /// false: Eq. 5.12, the input weights move only with a rewarded trial. true [hexafly's,
    /// docs/MODEL.md §2]: they move on every trial, as in Kohonen's map, so the lattice
    /// spreads over the errors the robot meets; the output weights stay reward-gated.
    bool inputAlwaysLearns = false;
    /// true [an option; it left hexafly's default, docs/MODEL.md §2]: the input weights never
    /// move (a fresh map's lattice stays where it was put: with the phases as input, a fixed
    /// tiling of the torus, each neuron the direction for its own region); overrides
    /// inputAlwaysLearns.
    bool inputFixed = false;
    /// > 0 [hexafly's, docs/MODEL.md §2]: the input weights move at this constant rate
    /// instead of Eq. 5.12's eta(t) (which stays >= 0.2): with inputs that learn on every trial,
    /// a slow rate lets the lattice follow the density of the errors the robot meets, as a
    /// Kohonen map's decaying rate does, instead of each winner jumping to the latest error.
    double inputRate = 0.0;
    /// false: Eq. 5.12 as printed, DRF > b_q. true [an option; it left hexafly's default,
    /// docs/MODEL.md §2]: learn only from true improvements, DRF > max(b_q, 0), since b_q turns
    /// negative near the target and the printed gate then learns slightly worse actions.
    bool strictImprovement = false;
    /// false: Eq. 5.9 as printed. true [hexafly's, docs/MODEL.md §2]: the increment is
    /// scaled by s = min(1, |e| / errorScaleBlS), so the map's outputs are directions and the
    /// error sets the step: a robot in band stays, one far off searches widely.
    bool errorScaledSteps = false;
    double errorScaleBlS = 0.1;  ///< BL/s, the error at which steps reach their full size
    /// With errorScaledSteps: s = clamp(e / errorScaleBlS, -1, 1) instead of |e|: the sign of
    /// the error turns the step round, so one neuron's direction serves both signs.
    bool signedSteps = false;
    /// With errorScaledSteps: an |e| below this is no error: the map proposes no step and
    /// learns nothing from the window after it [hexafly's, docs/MODEL.md §2; 0: none].
    double toleranceBlS = 0.0;
    /// With errorScaledSteps, for the speed learner: the step follows the smallest |e| of the
    /// last N windows (1: the last window's, the default; 2: one disturbed window does not throw
    /// the phases far).
    int confirmWindows = 1;
    /// For the speed learner: after this many windows in a row are lost to the avoidance
    /// reflex, the next loss counts as a trial that measured 0 BL/s, so that the map steps on
    /// instead of waiting for a clean window that a gait which falls and cannot turn away from
    /// a wall never gives [hexafly's, docs/MODEL.md §6; 0: never, the paper's].
    int stallWindows = 0;
    /// For the speed learner: a fall during a trial fails it [hexafly's, docs/MODEL.md §2]: the
    /// trial counts at 0 BL/s against the last valid reward (which stays the
    /// baseline) and the increment that led to it is undone. false: the paper's protocol, the
    /// window goes on and the time on the robot's back counts in its speed.
    bool fallFailsTrial = false;
    /// With errorScaledSteps: > 0 gives every full-size step this length (deg), in the direction
    /// of w_out + a lambda, so that the map's outputs are directions only and s alone sets how
    /// far a step goes [hexafly's, docs/MODEL.md §2]; 0: the output's own length counts.
    double stepLengthDeg = 0.0;
    /// input_dim 5 only: inputs 1-4 are two angles on circles of this radius (phi2, phi3);
    /// a fresh map tiles the torus with its lattice instead of drawing them at random, every
    /// neuron's error weight 0 (so that where the robot is picks the winner).
    double tiledAngleRadius = 0.0;
    /// With the phases as input (input_dim 5, two outputs) [hexafly's, docs/MODEL.md §2]: each
    /// neuron's output is a local linear map, w_out + A u, u the phases' offset from the
    /// neuron's own (phi2, phi3) (Ritter, Martinetz and Schulten's Motor Map
    /// with Jacobians), both learned from the rewarded trials by normalised least mean
    /// squares, so that the direction of a step can turn inside a tile. false: one direction
    /// per neuron (the paper's outputs).
    bool localLinear = false;
    /// With the phases as input, > 0 [hexafly's, docs/MODEL.md §2]: a step is the average of
    /// every neuron's output at the robot's phases, weighted by a Gaussian of width blendDeg
    /// (deg) in the phases' distance from each neuron's own (soft competition), so that the
    /// field of steps is continuous across tile boundaries; the winner still learns. 0: the
    /// winner's output alone (winner-take-all, the paper's).
    double blendDeg = 0.0;
    /// true [hexafly's, docs/MODEL.md §2]: each neuron's output is the mean of the directions
    /// of every rewarded trial that moved it, weighted by the neighbourhood (a rate of
    /// xi / (sum of its xi so far), Robbins-Monro's 1/n), so that it keeps everything it was
    /// taught. false: Eq. 5.12's rate eta(t), an exponential average that, at eta's floor,
    /// remembers about the last 1 / etaFloor rewarded trials.
    bool outputMean = false;
    /// true [hexafly's, docs/MODEL.md §2], for signed error-scaled steps: each neuron's output
    /// points down the speed's slope as estimated from every trial it tried, rewarded or not:
    /// the least-squares fit of the speed change to the step applied (dv ~ g . dphi, weighted
    /// by the neighbourhood), w_out = -g scaled to stepLengthDeg. false: the rewarded trials'
    /// directions (Eq. 5.12, or their mean with outputMean).
    bool outputSlope = false;
    /// A fresh map of these parameters tiles the phase torus with its lattice.
    bool tilesTheTorus() const { return tiledAngleRadius > 0 && inputDim == 5; }
};

/// Throws std::invalid_argument naming the parameter.
void validateMotorMapParams(const MotorMapParams& p);

/// The centre (phi2, phi3 in deg) of tile i of a rows x cols tiling of the phase torus:
/// column i % cols along phi2, row i / cols along phi3 (where a tiling map puts neuron i).
Eigen::Vector2d torusTileCentreDeg(int i, int rows, int cols);

/// A Motor Map file that cannot be read: the message names the file and the problem.
struct MotorMapFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The unit of a local linear map's offsets u: 30 deg, a quarter of a 3 x 3 tile, so that
/// over a tile u spreads about as widely as the constant term's regressor (1) and least mean
/// squares learns A about as fast as w_out.
inline constexpr double kLocalOffsetUnitDeg = 30.0;

class MotorMap {
public:
    using Vec = Eigen::VectorXd;

    struct Action {
        int winner = -1;
        Vec lambda;          ///< exploration draw (deg); zero when frozen
        Vec increment;       ///< A = s (w_out[q] + a[q] lambda) (deg), Eq. 5.9 (s = 1 unless errorScaledSteps)
        double scale = 1.0;  ///< s, the step's scale (errorScaledSteps); the map learns increment / s
        template <class Ar> void state(Ar& ar) { ar(winner, lambda, increment, scale); }
    };

    /// Weights drawn from the map's own generator, seeded here (no global RNG).
    MotorMap(const MotorMapParams& p, std::uint64_t seed);

    int neurons() const { return m_p.rows * m_p.cols; }
    /// The lattice tiles the (phi2, phi3) torus: the input is e and the phases, with a tiling radius.
    bool tilesTheTorus() const { return m_p.tilesTheTorus(); }
    const MotorMapParams& params() const { return m_p; }

    /// q = argmin_i |input - w_in[i]|.
    int winner(const Vec& input) const;
    /// The action for an input: explored (a[q] lambda added) unless frozen.
    Action propose(const Vec& input) { return propose(input, input(0)); }
    /// The same, with the error that scales the step (errorScaledSteps) given apart from the
    /// input (e.g. the error confirmed over several windows).
    Action propose(const Vec& input, double stepError);
    /// One learning step after the action was tried: drf = R(after) - R(before); speedChange
    /// (BL/s): v(after) - v(before), for outputSlope (NaN: not measured, e.g. a failed trial).
    /// Returns true when the reward gate passed (drf > b[q]). No-op when frozen.
    bool learn(const Action& action, const Vec& input, double drf,
               double speedChange = std::numeric_limits<double>::quiet_NaN());

    void setFrozen(bool f) { m_frozen = f; }
    /// A frozen map that still explores (a lambda, scaled like its steps); its weights stay.
    void setSearchWhenFrozen(bool s) { m_searchWhenFrozen = s; }
    bool searchWhenFrozen() const { return m_searchWhenFrozen; }
    bool frozen() const { return m_frozen; }
    /// > 0: while frozen, error-scaled steps reach full size at this error (BL/s) instead of
    /// the errorScaleBlS the map learned with [hexafly's, docs/MODEL.md §2]: the
    /// gain of the learned control law, set by the run, not saved with the map; 0: the map's own.
    void setFrozenErrorScale(double blS) { m_frozenErrorScale = blS; }

    /// Learning rate for a time t (Eq. 5.12).
    double eta(double t) const;
    /// Neighbourhood factor between neurons i and q (lattice distance, Gaussian).
    double neighbourhood(int i, int q) const;

    const Vec& wIn(int i) const { return m_wIn[i]; }
    const Vec& wOut(int i) const { return m_wOut[i]; }
    /// A of neuron i (localLinear; zero otherwise): deg of output per kLocalOffsetUnitDeg of offset.
    Eigen::Matrix2d jacobian(int i) const { return m_jac.empty() ? Eigen::Matrix2d::Zero() : m_jac[i]; }
    void setJacobian(int i, const Eigen::Matrix2d& a);
    /// outputMean: the sum of the neighbourhood factors of the rewarded trials that moved
    /// neuron i's output (0 otherwise, and before its first).
    double outputMass(int i) const { return m_outMass.empty() ? 0.0 : m_outMass[i]; }
    /// outputSlope: neuron i's estimate of the speed's slope (BL/s per deg of (phi2, phi3)) from
    /// the trials so far (zero before any, and without outputSlope).
    Eigen::Vector2d slope(int i) const;
    /// The phases' offset u of an input from neuron i's own phases, each component wrapped to
    /// [-180, 180] deg, in units of kLocalOffsetUnitDeg (localLinear maps; zero otherwise).
    Eigen::Vector2d phaseOffset(int i, const Vec& input) const;
    /// The same in degrees, for any map with the phases as input (zero otherwise).
    Eigen::Vector2d phaseOffsetDeg(int i, const Vec& input) const;
    /// The step before search and scaling: the winner's output, or with blendDeg > 0 the
    /// Gaussian-weighted average of all the neurons' outputs at the input's phases.
    Vec blendedOutput(int winner, const Vec& input) const;
    /// What neuron i proposes for an input, before search and scaling: w_out, plus A u for a
    /// local linear map.
    Vec output(int i, const Vec& input) const;
    double a(int i) const { return m_a[i]; }
    double b(int i) const { return m_b[i]; }
    int wins(int i) const { return m_wins[i]; }
    std::int64_t learningSteps() const { return m_t; }

    void setWeights(int i, const Vec& wIn, const Vec& wOut);
    void setAmplitude(int i, double a) { m_a[i] = a; }
    void setExpectation(int i, double b) { m_b[i] = b; }

    /// Saves to a JSON file atomically (format documented in docs/FORMATS.md).
    void save(const std::string& file) const;
    /// Loads a saved map. Throws MotorMapFileError naming the file and the problem.
    static MotorMap load(const std::string& file);
    /// The same from the file's text; `file` names it in the messages.
    static MotorMap parse(const std::string& text, const std::string& file);

    /// Checkpoint state (io/state_archive.h): the members that change while it runs.
    template <class Ar> void state(Ar& ar) {
        ar(m_rng, m_wIn, m_wOut, m_a, m_b, m_wins, m_t, m_frozen, m_searchWhenFrozen);
        if (m_p.localLinear)  // (only then: other maps' checkpoints stay as they were)
            ar(m_jac);
        if (m_p.outputMean)  // (the same)
            ar(m_outMass);
        if (m_p.outputSlope)  // (the same)
            ar(m_slopeS, m_slopeR);
        if constexpr (Ar::kLoading)
            checkLoadedState();
    }
    /// An action of this map's shapes (a loaded one is checked: CheckpointError otherwise).
    void checkAction(const Action& a) const;

private:
    Vec outputAt(int i, const Eigen::Vector2d& offsetDeg) const;  ///< output() with the offset known
    void learnSlope(int q, const Vec& step, double speedChange);  ///< outputSlope's fit, and w_out from it
    void checkLoadedState() const;  ///< sizes as the parameters say; CheckpointError otherwise
    /// A map file's slope_moments of neuron i; MotorMapFileError naming the file otherwise.
    void readSlopeMoments(int i, const std::vector<double>& v, const std::string& file);
    static MotorMap fromJson(const nlohmann::json& j, const std::string& file);
    double gaussian();

    MotorMapParams m_p;
    std::mt19937_64 m_rng;
    std::vector<Vec> m_wIn, m_wOut;
    std::vector<Eigen::Matrix2d> m_jac;     ///< localLinear only: A per neuron
    std::vector<double> m_outMass;          ///< outputMean only: sum of xi of the rewarded trials
    std::vector<Eigen::Matrix2d> m_slopeS;  ///< outputSlope only: sum of xi dphi dphi^T (deg^2)
    std::vector<Eigen::Vector2d> m_slopeR;  ///< ... and of xi dphi dv (deg BL/s)
    std::vector<double> m_a, m_b;
    std::vector<int> m_wins;
    std::int64_t m_t = 0;
    bool m_frozen = false;
    bool m_searchWhenFrozen = false;
    double m_frozenErrorScale = 0.0;
};

}  // namespace hexafly
