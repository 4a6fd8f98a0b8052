// The Motor Map as an agent of the speed-control environment (lab/envs/speed_control_env.h):
// the map a learn run of the same spec starts with and the same deciding half of the protocol
// (core/learning/map_agent.h), fed the environment's events instead of run by the session. A
// loop of reset, then step with each action this agent returns, reproduces `learn` with that
// seed: the same trials, the same map (tests/python/test_envs.py).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/learning/map_agent.h"
#include "core/learning/motor_map.h"
#include "lab/envs/speed_control_env.h"
#include "lab/registry/experiment_spec.h"

namespace hexafly {

class MotorMapAgent {
public:
    /// The map and rules of spec's model, seeded from spec.seed as a learn run seeds its map
    /// (or spec.mapFile); learning.controller=gait_line: the gait line's baseline instead.
    explicit MotorMapAgent(const ExperimentSpec& spec);
    MotorMapAgent(MotorMapAgent&&) noexcept;
    MotorMapAgent& operator=(MotorMapAgent&&) noexcept;
    ~MotorMapAgent();

    /// One environment step's events (reset's too): learns from the trials and returns the next
    /// action when the step ended with one (nullopt: it did not, e.g. the episode ran out).
    std::optional<PhaseIncrement> observe(const std::vector<EnvEvent>& events);
    const MotorMap& map() const { return *m_map; }
    /// Every trial as learn's CSV has it (learn.csv: iteration, t, speed, ... improved).
    const std::vector<LearnIteration>& iterations() const { return m_log; }

private:
    LearnIteration scored(const EnvEvent& e, bool measured);

    std::unique_ptr<MotorMap> m_map;
    std::unique_ptr<MapAgent> m_agent;
    std::vector<LearnIteration> m_log;
};

}  // namespace hexafly
