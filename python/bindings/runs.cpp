// run() and study(): what `hexafly --headless EXPERIMENT` and `hexafly --headless study` do,
// from Python: the same spec from the same registry values, the same folder claim, the same
// files (figures aside: they are drawn by the Qt plots the module does not link). The GIL is
// released while the simulation runs; progress comes back through a Python callable.

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "core/io/output_dir.h"
#include "lab/registry/experiment_spec.h"
#include "lab/registry/registry.h"
#include "lab/result_folder.h"
#include "lab/runners/run_checkpoint.h"
#include "lab/runners/run_experiment.h"
#include "lab/studies/study.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace hexafly::python {

namespace {

// Progress to a Python callable(label, fraction, value, unit), at most about 100 calls a stage;
// each call also lets Python handle its signals, so Ctrl-C stops a long run (the folder stays
// as a kill leaves it, ready to resume).
class PythonProgress : public ProgressSink {
public:
    explicit PythonProgress(py::object callback) : m_callback(std::move(callback)) {}
    void begin(const std::string& label, double total, const std::string& unit) override {
        m_label = label;
        m_unit = unit;
        m_total = total;
        m_last = -1;
        call(0.0, 0.0);
    }
    void update(double fraction, double value) override {
        if (fraction - m_last >= 0.01 || fraction >= 1.0)
            call(fraction, value);
    }
    void end() override { call(1.0, m_total); }

private:
    void call(double fraction, double value) {
        m_last = fraction;
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0)
            throw py::error_already_set();
        if (!m_callback.is_none())
            m_callback(m_label, fraction, value, m_unit);
    }
    py::object m_callback;
    std::string m_label, m_unit;
    double m_total = 0, m_last = -1;
};

std::filesystem::path outFolder(const std::string& out, const std::string& label) {
    return out.empty() ? OutputDir::defaultFor(label) : std::filesystem::path(out);
}

// The run's spec as the command line builds it: the experiment's defaults, then the values.
ExperimentSpec specOf(const std::string& experiment, const std::string& valuesJson) {
    ExperimentSpec spec = ExperimentSpec::forKind(experimentKindOf(experiment));
    applyParams(spec, valuesFromJson(valuesJson));
    return spec;
}

// work() with the GIL released (Python objects are made again once it has returned).
template <class F> auto released(F work) {
    py::gil_scoped_release nogil;
    return work();
}

// The same; when it fails, what it wrote into dir is removed, unless Python interrupted it
// (Ctrl-C): then the folder stays as a kill leaves it, ready to resume.
template <class F> auto releasedOrAbandoned(OutputDir& dir, F work) {
    try {
        return released(work);
    } catch (const py::error_already_set&) {
        throw;
    } catch (...) {
        dir.abandon();
        throw;
    }
}

py::dict runResult(const std::filesystem::path& dir, const RunSummary& s) {
    py::dict d;
    d["folder"] = dir.string();
    d["status"] = s.blewUp ? "blew_up" : "ok";
    d["message"] = s.message;
    return d;
}

py::dict run(const std::string& experiment, const std::string& valuesJson, const std::string& out, bool overwrite,
             int threads, py::object progress) {
    const ExperimentSpec spec = specOf(experiment, valuesJson);  // (bad values: before any folder)
    OutputDir dir;
    const auto lock = claimResultFolder(outFolder(out, experiment), dir, overwrite);
    PythonProgress sink(std::move(progress));
    RunOptions opt;
    opt.threads = threads;
    const ExperimentRun r = releasedOrAbandoned(dir, [&] { return runExperiment(spec, dir, sink, opt); });
    return runResult(dir.path(), r.summary);
}

py::dict resume(const std::string& folder, int threads, py::object progress) {
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        PyErr_SetString(PyExc_FileNotFoundError, (folder + ": is not a folder (nothing to resume)").c_str());
        throw py::error_already_set();
    }
    OutputDir dir;
    const auto lock = claimResultFolder(folder, dir, false, true);
    PythonProgress sink(std::move(progress));
    if (std::filesystem::exists(dir.path() / "study.json")) {
        const StudyPlan plan = readStudyPlan(dir.path());
        released([&] { return runStudy(plan.definition, dir.path(), threads, plan.shard, sink, {}, true); });
        return runResult(dir.path(), RunSummary{});
    }
    const ExperimentSpec spec = readRunPlan(dir.path());
    RunOptions opt;
    opt.threads = threads;
    opt.resume = true;
    const ExperimentRun r = released([&] { return runExperiment(spec, dir, sink, opt); });
    return runResult(dir.path(), r.summary);
}

// vary: [(name, [JSON texts])]: each a factor, its values checked as the command line's --vary.
StudyDefinition studyOf(const std::string& experiment, const std::string& baseJson,
                        const std::vector<std::uint64_t>& seeds,
                        const std::vector<std::pair<std::string, std::vector<std::string>>>& vary) {
    StudyDefinition d;
    d.kind = experimentKindOf(experiment);
    d.base = valuesFromJson(baseJson);
    d.seeds = seeds;
    if (seeds.empty())
        throw std::invalid_argument("seeds: a study needs at least one seed");
    ExperimentSpec check = ExperimentSpec::forKind(d.kind);
    applyParams(check, d.base);
    for (const auto& [name, texts] : vary) {
        const ExperimentParam* p = findExperimentParam(name);
        if (!p)
            throw ParamError(name, "unknown parameter '" + name + "' (hexafly.parameters() lists them)");
        StudyFactor f{name, p->info.name, {}, {}};
        for (const std::string& t : texts) {
            const nlohmann::json v = nlohmann::json::parse(t);
            std::map<std::string, nlohmann::json> values = d.base;
            values[p->info.name] = v;
            ExperimentSpec s = ExperimentSpec::forKind(d.kind);
            applyParams(s, values);
            f.values.push_back(v);
            f.texts.push_back(formatParamValue(v));
        }
        if (f.values.empty())
            throw ParamError(name, "vary " + name + ": no values");
        d.factors.push_back(std::move(f));
    }
    return d;
}

py::dict study(const std::string& experiment, const std::string& baseJson, const std::vector<std::uint64_t>& seeds,
               const std::vector<std::pair<std::string, std::vector<std::string>>>& vary, const std::string& out,
               bool overwrite, int threads, py::object progress) {
    const StudyDefinition def = studyOf(experiment, baseJson, seeds, vary);
    OutputDir dir;
    const auto lock = claimResultFolder(outFolder(out, "study-" + experiment), dir, overwrite);
    PythonProgress sink(std::move(progress));
    const StudyResult r = releasedOrAbandoned(dir, [&] { return runStudy(def, dir.path(), threads, Shard{}, sink); });
    py::dict d;
    d["folder"] = dir.path().string();
    int ok = 0;
    for (const StudyRow& row : r.rows)
        ok += row.status == "ok";
    d["runs"] = r.rows.size();
    d["ok"] = ok;
    d["wall_time_s"] = r.wallTimeS;
    return d;
}

}  // namespace

void bindRuns(py::module_& m) {
    m.def("run", &run, py::arg("experiment"), py::arg("values_json"), py::arg("out"), py::arg("overwrite"),
          py::arg("threads"), py::arg("progress"));
    m.def("resume", &resume, py::arg("folder"), py::arg("threads"), py::arg("progress"));
    m.def("study", &study, py::arg("experiment"), py::arg("base_json"), py::arg("seeds"), py::arg("vary"),
          py::arg("out"), py::arg("overwrite"), py::arg("threads"), py::arg("progress"));
}

}  // namespace hexafly::python
