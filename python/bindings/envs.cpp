// The speed-control environment, its vector on C++ threads, and the Motor Map agent
// (lab/envs/): python/hexafly/envs.py makes the Gymnasium-style classes of them. Stepping
// releases the GIL; a vector's environments step on worker threads of its own, each with its
// own ODE data, kept for the vector's life.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "lab/envs/motor_map_agent.h"
#include "lab/envs/speed_control_env.h"
#include "lab/registry/registry.h"
#include "physics/learning_session.h"
#include "physics/ode_runtime.h"
#include "physics/simulation.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace hexafly::python {

namespace {

ExperimentSpec learnSpecOf(const std::string& valuesJson) {
    ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
    applyParams(spec, valuesFromJson(valuesJson));
    return spec;
}

std::optional<ReferenceProfile> profileOf(const std::vector<double>& speeds, const std::vector<double>& starts) {
    if (speeds.empty())
        return std::nullopt;
    if (starts.size() != speeds.size())
        throw std::invalid_argument("reference: one start (s) per speed (BL/s)");
    return ReferenceProfile{starts, speeds};
}

const char* kindName(EnvEvent::Kind k) {
    switch (k) {
    case EnvEvent::Kind::Applied: return "applied";
    case EnvEvent::Kind::Trial: return "trial";
    case EnvEvent::Kind::Stall: return "stall";
    case EnvEvent::Kind::FailedTrial: return "failed_trial";
    case EnvEvent::Kind::Restart: return "restart";
    }
    return "?";
}

// A few worker threads that live as long as their owner: run(n, work) calls work(i) for every
// i < n, item i on thread i % threads (the caller's thread is thread 0), and rethrows the
// first error after all are done.
class WorkerPool {
public:
    explicit WorkerPool(int threads) {
        for (int t = 1; t < threads; ++t)
            m_threads.emplace_back([this, t] { loop(t); });
    }
    ~WorkerPool() {
        {
            std::lock_guard<std::mutex> g(m_mutex);
            m_stop = true;
        }
        m_wake.notify_all();
        for (std::thread& t : m_threads)
            t.join();
    }
    int threads() const { return int(m_threads.size()) + 1; }

    void run(std::size_t n, const std::function<void(std::size_t)>& work) {
        {
            std::lock_guard<std::mutex> g(m_mutex);
            m_work = &work;
            m_count = n;
            m_pending = int(m_threads.size());
            m_error = nullptr;
            ++m_round;
        }
        m_wake.notify_all();
        share(0);
        std::unique_lock<std::mutex> g(m_mutex);
        m_done.wait(g, [&] { return m_pending == 0; });
        m_work = nullptr;
        if (m_error)
            std::rethrow_exception(m_error);
    }

private:
    void share(int t) {
        ensureOdeForThisThread();
        for (std::size_t i = std::size_t(t); i < m_count; i += std::size_t(threads())) {
            try {
                (*m_work)(i);
            } catch (...) {
                std::lock_guard<std::mutex> g(m_mutex);
                if (!m_error)
                    m_error = std::current_exception();
            }
        }
    }
    void loop(int t) {
        std::uint64_t seen = 0;
        for (;;) {
            {
                std::unique_lock<std::mutex> g(m_mutex);
                m_wake.wait(g, [&] { return m_stop || m_round != seen; });
                if (m_stop)
                    return;
                seen = m_round;
            }
            share(t);
            {
                std::lock_guard<std::mutex> g(m_mutex);
                --m_pending;
            }
            m_done.notify_all();
        }
    }

    std::vector<std::thread> m_threads;
    std::mutex m_mutex;
    std::condition_variable m_wake, m_done;
    const std::function<void(std::size_t)>* m_work = nullptr;
    std::size_t m_count = 0;
    int m_pending = 0;
    std::uint64_t m_round = 0;
    bool m_stop = false;
    std::exception_ptr m_error;
};

class PyEnvVector {
public:
    PyEnvVector(const std::string& valuesJson, int n, int threads) : m_pool(std::max(1, std::min(threads, n))) {
        if (n < 1)
            throw std::invalid_argument("a vector of environments needs n >= 1");
        const ExperimentSpec spec = learnSpecOf(valuesJson);
        for (int i = 0; i < n; ++i)
            m_envs.emplace_back(spec);
    }
    std::size_t size() const { return m_envs.size(); }
    int threads() const { return m_pool.threads(); }

    /// One seed and one reference (speeds, starts; empty: the spec's) per environment.
    std::vector<EnvStep> reset(const std::vector<std::uint64_t>& seeds, const std::vector<std::vector<double>>& speeds,
                               const std::vector<std::vector<double>>& starts) {
        const std::size_t n = m_envs.size();
        if (seeds.size() != n || speeds.size() != n || starts.size() != n)
            throw std::invalid_argument("reset: one seed and one reference per environment");
        std::vector<std::optional<ReferenceProfile>> profiles;
        for (std::size_t i = 0; i < n; ++i)
            profiles.push_back(profileOf(speeds[i], starts[i]));
        std::vector<EnvStep> out(n);
        py::gil_scoped_release nogil;
        m_pool.run(n, [&](std::size_t i) { out[i] = m_envs[i].reset(seeds[i], profiles[i]); });
        return out;
    }
    /// An environment whose episode is over is not stepped (truncated, no events) until reset.
    std::vector<EnvStep> step(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions) {
        if (actions.ndim() != 2 || std::size_t(actions.shape(0)) != m_envs.size() || actions.shape(1) != 2)
            throw std::invalid_argument("step: actions of shape (" + std::to_string(m_envs.size()) + ", 2) in deg");
        std::vector<PhaseIncrement> a(m_envs.size());
        for (std::size_t i = 0; i < a.size(); ++i)
            a[i] = {actions.at(py::ssize_t(i), 0), actions.at(py::ssize_t(i), 1)};
        std::vector<EnvStep> out(m_envs.size());
        py::gil_scoped_release nogil;
        m_pool.run(m_envs.size(), [&](std::size_t i) {
            if (m_envs[i].episodeOver())
                out[i].truncated = true;  // (it waits for the others: no step, no events)
            else
                out[i] = m_envs[i].step(a[i]);
        });
        return out;
    }

private:
    std::vector<SpeedControlEnv> m_envs;
    WorkerPool m_pool;
};

}  // namespace

void bindEnvs(py::module_& m) {
    py::class_<EnvEvent>(m, "EnvEvent")
        .def_property_readonly("kind", [](const EnvEvent& e) { return kindName(e.kind); })
        .def_readonly("t_s", &EnvEvent::tS)
        .def_readonly("speed_bl_s", &EnvEvent::speedBlS)
        .def_readonly("reference_bl_s", &EnvEvent::refBlS)
        .def_readonly("error_bl_s", &EnvEvent::error)
        .def_readonly("reward", &EnvEvent::reward)
        .def_property_readonly("phases_deg",
                               [](const EnvEvent& e) { return py::make_tuple(e.phases.phi2, e.phases.phi3); })
        .def_property_readonly("increment_deg",
                               [](const EnvEvent& e) { return py::make_tuple(e.increment.dphi2, e.increment.dphi3); })
        .def("__repr__", [](const EnvEvent& e) {
            return "<EnvEvent " + std::string(kindName(e.kind)) + " at " + std::to_string(e.tS) + " s>";
        });
    py::class_<EnvStep>(m, "EnvStep")
        .def_readonly("events", &EnvStep::events)
        .def_readonly("truncated", &EnvStep::truncated)
        .def_readonly("terminated", &EnvStep::terminated)
        .def_readonly("falls", &EnvStep::falls)
        .def_readonly("discarded_windows", &EnvStep::discardedWindows)
        .def_readonly("avoidance_events", &EnvStep::avoidanceEvents)
        .def_readonly("recoveries", &EnvStep::recoveries)
        .def_property_readonly("last_trial", [](const EnvStep& s) -> py::object {
            const EnvEvent* e = s.lastTrial();
            return e ? py::cast(*e) : py::none();
        });
    py::class_<SpeedControlEnv>(m, "SpeedControlEnv")
        .def(py::init([](const std::string& values) { return SpeedControlEnv(learnSpecOf(values)); }))
        .def(
            "reset",
            [](SpeedControlEnv& env, std::uint64_t seed, const std::vector<double>& speeds,
               const std::vector<double>& starts) {
                const auto profile = profileOf(speeds, starts);
                py::gil_scoped_release nogil;
                ensureOdeForThisThread();
                return env.reset(seed, profile);
            },
            py::arg("seed"), py::arg("speeds") = std::vector<double>{}, py::arg("starts") = std::vector<double>{})
        .def(
            "step",
            [](SpeedControlEnv& env, double dphi2, double dphi3) {
                py::gil_scoped_release nogil;
                ensureOdeForThisThread();
                return env.step({dphi2, dphi3});
            },
            py::arg("dphi2"), py::arg("dphi3"))
        .def_property_readonly("episode_over", &SpeedControlEnv::episodeOver)
        .def_property_readonly("time_s", &SpeedControlEnv::timeS)
        .def_property_readonly("duration_s", [](const SpeedControlEnv& e) { return e.spec().durationS; })
        .def_property_readonly("phases_deg",
                               [](const SpeedControlEnv& e) {
                                   const PhasePair p = e.simulation().controller().phases();
                                   return py::make_tuple(p.phi2, p.phi3);
                               })
        .def_property_readonly("settings_json",
                               [](const SpeedControlEnv& e) { return settingsOf(e.episodeSpec()).dump(); });
    py::class_<PyEnvVector>(m, "SpeedControlVector")
        .def(py::init<const std::string&, int, int>(), py::arg("values_json"), py::arg("n"), py::arg("threads"))
        .def("__len__", &PyEnvVector::size)
        .def_property_readonly("threads", &PyEnvVector::threads)
        .def("reset", &PyEnvVector::reset, py::arg("seeds"), py::arg("speeds"), py::arg("starts"))
        .def("step", &PyEnvVector::step, py::arg("actions"));
    py::class_<MotorMapAgent>(m, "MotorMapAgent")
        .def(py::init([](const std::string& values) { return MotorMapAgent(learnSpecOf(values)); }))
        .def(
            "observe",
            [](MotorMapAgent& a, const EnvStep& s) -> py::object {
                const auto next = a.observe(s.events);
                return next ? py::object(py::make_tuple(next->dphi2, next->dphi3)) : py::object(py::none());
            },
            py::arg("step"))
        .def("save", [](const MotorMapAgent& a, const std::string& file) { a.map().save(file); })
        .def_property_readonly("neurons", [](const MotorMapAgent& a) { return a.map().neurons(); })
        .def_property_readonly("iterations", [](const MotorMapAgent& a) {
            py::dict cols;
            const auto& its = a.iterations();
            auto col = [&](const char* name, auto get) {
                py::array_t<double> v(py::ssize_t(its.size()));
                for (std::size_t k = 0; k < its.size(); ++k)
                    v.mutable_at(py::ssize_t(k)) = double(get(its[k]));
                cols[name] = v;
            };
            col("iteration", [](const LearnIteration& it) { return it.index; });
            col("t", [](const LearnIteration& it) { return it.tS; });
            col("speed_bl_s", [](const LearnIteration& it) { return it.speedBlS; });
            col("v_ref", [](const LearnIteration& it) { return it.refBlS; });
            col("error", [](const LearnIteration& it) { return it.error; });
            col("reward", [](const LearnIteration& it) { return it.reward; });
            col("drf", [](const LearnIteration& it) { return it.drf; });
            col("winner", [](const LearnIteration& it) { return it.winner; });
            col("dphi2", [](const LearnIteration& it) { return it.dphi2; });
            col("dphi3", [](const LearnIteration& it) { return it.dphi3; });
            col("improved", [](const LearnIteration& it) { return it.improved ? 1 : 0; });
            return cols;
        });
}

}  // namespace hexafly::python
