// hexafly.Simulation: the robot and, for the learning experiments, its learning session,
// built from registry values as a run of that experiment builds them, stepped from Python.
// step(n) releases the GIL. The state's arrays are read-only views of the simulation's own
// memory (no copies): they show the state after the latest step; copy one to keep it.
#include <memory>
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/io/state_archive.h"
#include "lab/registry/experiment_spec.h"
#include "lab/registry/registry.h"
#include "lab/runners/learning_experiments.h"
#include "lab/runners/walking_experiments.h"
#include "physics/learning_session.h"
#include "physics/ode_runtime.h"
#include "physics/recording/plot_samples.h"
#include "physics/recording/run_recorder.h"
#include "physics/simulation.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace hexafly::python {

namespace {

class PySimulation {
public:
    PySimulation(const std::string& experiment, const std::string& valuesJson) {
        const ExperimentKind k = experimentKindOf(experiment);
        if (!isRobotKind(k))
            throw std::invalid_argument("Simulation: experiment '" + experiment +
                                        "' does not walk the robot (walk, gaits, landscape, learn, track, generalize)");
        m_spec = ExperimentSpec::forKind(k);
        applyParams(m_spec, valuesFromJson(valuesJson));
        m_sim = std::make_unique<Simulation>(m_spec.sim, m_spec.seed);
        if (isLearningKind(k))
            m_session = makeLearningSession(m_spec, *m_sim);
    }

    // n physics steps (GIL released); stops early, raising, on a blow-up.
    void step(std::int64_t n) {
        if (n < 0)
            throw std::invalid_argument("step: n must be >= 0, got " + std::to_string(n));
        py::gil_scoped_release nogil;
        ensureOdeForThisThread();  // (a Python thread other than the one that made it may step it)
        for (std::int64_t i = 0; i < n; ++i) {
            m_sim->step();
            m_hash.add(m_sim->snapshot());
            const bool iterated = m_session && m_session->afterStep();
            if (m_recorder) {
                m_recorder->step(*m_sim, m_session ? sampleOf(*m_sim, *m_session) : sampleOf(*m_sim, 0.0, 0));
                if (iterated)
                    m_recorder->iteration(learnSampleOf(m_session->learner().iterations().back(), m_session->map()));
            }
        }
    }

    const SimSnapshot& snapshot() const { return m_sim->snapshot(); }
    Simulation& sim() { return *m_sim; }
    LearningSession& session() {
        if (!m_session)
            throw std::logic_error("this simulation has no learning session (make it for learn, track or generalize)");
        return *m_session;
    }
    bool hasSession() const { return m_session != nullptr; }
    const ExperimentSpec& spec() const { return m_spec; }
    std::string hash() const { return m_hash.hex(); }

    py::bytes checkpoint() {
        StateWriter w;
        m_sim->saveState(w);
        if (m_session)
            m_session->state(w);
        w(m_hash);
        return py::bytes(w.data());
    }
    void restore(const std::string& bytes) {
        StateReader r(bytes);
        m_sim->loadState(r);
        if (m_session)
            m_session->state(r);
        r(m_hash);
    }

    void record(const std::string& path, double rateHz) {
        nlohmann::json meta{
            {"experiment", experimentName(m_spec.kind)}, {"seed", m_spec.seed}, {"settings", settingsOf(m_spec)}};
        m_recorder = std::make_unique<RunRecorder>(path, *m_sim, meta, rateHz, PartFile::Open::Fresh);
    }
    void closeRecording() {
        if (m_recorder)
            m_recorder->commit();
        m_recorder.reset();
    }

private:
    ExperimentSpec m_spec;
    std::unique_ptr<Simulation> m_sim;
    std::unique_ptr<LearningSession> m_session;
    std::unique_ptr<RunRecorder> m_recorder;
    TrajectoryHash m_hash;
};

// A read-only numpy view of n doubles (shape) at p, kept alive by owner.
py::array view(const double* p, std::vector<py::ssize_t> shape, py::handle owner) {
    std::vector<py::ssize_t> strides(shape.size());
    py::ssize_t s = sizeof(double);
    for (std::size_t i = shape.size(); i-- > 0;) {
        strides[i] = s;
        s *= shape[i];
    }
    py::array a(py::dtype::of<double>(), shape, strides, p, owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

template <std::size_t N> py::array boolArray(const std::array<bool, N>& a) {
    py::array_t<bool> out(N);
    for (std::size_t i = 0; i < N; ++i)
        out.mutable_at(i) = a[i];
    return std::move(out);
}

py::dict stateOf(py::object self) {
    PySimulation& ps = self.cast<PySimulation&>();
    const SimSnapshot& s = ps.snapshot();
    py::dict d;
    d["time_s"] = s.time;
    d["step"] = s.step;
    d["body_position_mm"] = view(s.body.xyz.data(), {3}, self);
    d["body_rotation"] = view(s.body.rot.data(), {3, 3}, self).attr("T");  // (Eigen is column-major)
    d["body_velocity_mm_s"] = view(s.bodyVelocity.data(), {3}, self);
    d["heading_deg"] = s.headingDeg;
    d["roll_deg"] = s.rollDeg;
    d["pitch_deg"] = s.pitchDeg;
    d["upright"] = s.upright;
    d["joint_angle_deg"] = view(s.jointAngleDeg.data(), {py::ssize_t(s.jointAngleDeg.size())}, self);
    d["joint_target_deg"] = view(s.jointTargetDeg.data(), {py::ssize_t(s.jointTargetDeg.size())}, self);
    d["foot_contact"] = boolArray(s.footContact);
    d["stance_commanded"] = boolArray(s.stanceCommanded);
    d["foot_position_mm"] = view(s.footPosition[0].data(), {py::ssize_t(s.footPosition.size()), 3}, self);
    d["foot_force_nN"] = view(s.footForce[0].data(), {py::ssize_t(s.footForce.size()), 3}, self);
    d["command_cells"] = view(s.commandCells[0].data(), {py::ssize_t(s.commandCells.size()), 2}, self);
    d["phases_deg"] = py::make_tuple(s.phi2, s.phi3);
    d["stability_margin_mm"] = s.stabilityMarginMm;
    d["body_length_mm"] = s.bodyLengthMm;
    if (ps.hasSession()) {
        const auto& its = ps.session().learner().iterations();
        d["iterations"] = its.size();
        d["window_speed_bl_s"] = its.empty() ? py::object(py::none()) : py::object(py::float_(its.back().speedBlS));
        d["reference_bl_s"] = ps.session().reference().at(s.time);
        d["falls"] = ps.session().falls();
    }
    return d;
}

}  // namespace

void bindSimulation(py::module_& m) {
    py::class_<PySimulation>(m, "Simulation")
        .def(py::init<const std::string&, const std::string&>(), py::arg("experiment"), py::arg("values_json"))
        .def("step", &PySimulation::step, py::arg("n") = 1)
        .def_property_readonly("state", [](py::object self) { return stateOf(self); })
        .def_property_readonly("time_s", [](const PySimulation& s) { return s.snapshot().time; })
        .def_property_readonly("dt_s", [](PySimulation& s) { return s.sim().dt(); })
        .def_property_readonly("trajectory_hash", &PySimulation::hash)
        .def_property_readonly("settings_json", [](const PySimulation& s) { return settingsOf(s.spec()).dump(); })
        .def("set_phases",
             [](PySimulation& s, double phi2, double phi3) {
                 s.sim().controller().setPhases({phi2, phi3});
             })
        .def("set_period",
             [](PySimulation& s, double seconds) {
                 if (s.hasSession())
                     s.session().setStepPeriod(seconds);
                 else
                     s.sim().controller().setStepPeriod(seconds);
             })
        .def("set_reference",
             [](PySimulation& s, const std::vector<double>& speeds, const std::vector<double>& starts) {
                 LearningSession& session = s.session();
                 // Checked as the registry checks reference.* (a copy of the spec takes them).
                 ExperimentSpec check = s.spec();
                 std::map<std::string, nlohmann::json> values{{"reference.speeds_bl_s", speeds}};
                 if (!starts.empty())
                     values["reference.starts_s"] = starts;
                 else
                     check.profile.startsS.clear();
                 applyParams(check, values);
                 session.setReference(check.referenceProfile());
             })
        .def("checkpoint", &PySimulation::checkpoint)
        .def("restore", &PySimulation::restore)
        .def("record", &PySimulation::record, py::arg("path"), py::arg("rate_hz"))
        .def("close_recording", &PySimulation::closeRecording);
}

}  // namespace hexafly::python
