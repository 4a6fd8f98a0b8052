// _hexafly: errors, the registry and the models as Python data.
#include <pybind11/stl.h>

#include "core/io/output_dir.h"
#include "core/io/recording_file.h"
#include "core/io/state_archive.h"
#include "core/learning/motor_map.h"
#include "lab/registry/experiment_spec.h"
#include "lab/registry/models.h"
#include "lab/registry/registry.h"
#include "lab/registry/scenario.h"
#include "lab/result_folder.h"
#include "lab/studies/study.h"
#include "physics/robot_description.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace hexafly::python {

ExperimentKind experimentKindOf(const std::string& name) {
    const std::optional<ExperimentKind> k = parseExperimentKind(name);
    if (!k)
        throw std::invalid_argument("unknown experiment '" + name + "' (one of " + experimentNameList() + ")");
    return *k;
}

std::map<std::string, nlohmann::json> valuesFromJson(const std::string& text) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object())
        throw std::invalid_argument("parameters must be a dict of {dotted name: value}");
    std::map<std::string, nlohmann::json> out;
    for (auto it = j.begin(); it != j.end(); ++it)
        out[it.key()] = it.value();
    return out;
}

void registerErrors(py::module_& m) {
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const ParamError& e) {
            const std::string what = e.what();
            const std::string msg = what.rfind(e.field, 0) == 0 || e.field.empty() ? what : e.field + ": " + what;
            PyErr_SetString(PyExc_ValueError, msg.c_str());
        } catch (const ResultFolderError& e) {
            PyErr_SetString(PyExc_FileExistsError, e.what());
        } catch (const RobotFileError& e) {
            const std::string what = e.what();
            PyErr_SetString(what.find("not found") != std::string::npos ? PyExc_FileNotFoundError : PyExc_OSError,
                            ("bad robot file: " + what).c_str());
        } catch (const MotorMapFileError& e) {
            PyErr_SetString(PyExc_OSError, (std::string("bad Motor Map file: ") + e.what()).c_str());
        } catch (const ScenarioError& e) {
            const std::string what = e.what();
            PyErr_SetString(what.find("cannot open") != std::string::npos ? PyExc_FileNotFoundError : PyExc_ValueError,
                            ("bad scenario file: " + what).c_str());
        } catch (const RecordingFileError& e) {
            PyErr_SetString(PyExc_OSError, (std::string("bad recording: ") + e.what()).c_str());
        } catch (const CheckpointError& e) {
            PyErr_SetString(PyExc_ValueError, (std::string("bad checkpoint: ") + e.what()).c_str());
        } catch (const StudyResumeError& e) {
            PyErr_SetString(PyExc_OSError, (std::string("cannot resume: ") + e.what()).c_str());
        } catch (const std::invalid_argument& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const std::filesystem::filesystem_error& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });
    (void)m;
}

namespace {

py::dict paramDict(const ExperimentParam& p) {
    const ParamInfo& i = p.info;
    py::dict d;
    d["name"] = i.name;
    d["option"] = i.cli.empty() ? py::object(py::none()) : py::object(py::str("--" + i.cli));
    d["unit"] = i.unit;
    static const char* types[] = {"real", "integer", "bool", "choice", "text", "reals", "json"};
    d["type"] = types[static_cast<int>(i.type)];
    d["range"] = i.rangeText();
    d["choices"] = i.choices;
    d["description"] = i.description;
    d["null_means"] = i.nullable ? py::object(py::str(i.nullMeaning)) : py::object(py::none());
    py::list kinds;
    for (ExperimentKind k : allExperimentKinds())
        if (paramAppliesTo(p, k))
            kinds.append(experimentName(k));
    d["experiments"] = kinds;
    return d;
}

py::dict modelDict(const Model& m) {
    py::dict d;
    d["name"] = m.name;
    d["description"] = m.description;
    py::dict values;
    for (const ModelValue& v : m.values)
        values[py::str(v.param)] = py::str(jsonText(v.value));
    d["values"] = values;  // JSON texts (hexafly/__init__.py decodes them)
    return d;
}

}  // namespace

void bindRegistry(py::module_& m) {
    m.def(
        "parameters",
        [] {
            py::list out;
            for (const ExperimentParam& p : experimentParams())
                out.append(paramDict(p));
            return out;
        },
        "Every registered parameter: name, option, unit, type, range, choices, description, null_means (what null\n"
        "stands for, where a value may be null), experiments.");
    m.def(
        "defaults",
        [](const std::string& experiment) {
            return settingsOf(ExperimentSpec::forKind(experimentKindOf(experiment))).dump();
        },
        "The JSON text of an experiment's default settings {dotted name: value}.");
    m.def(
        "settings",
        [](const std::string& experiment, const std::string& valuesJson) {
            ExperimentSpec spec = ExperimentSpec::forKind(experimentKindOf(experiment));
            applyParams(spec, valuesFromJson(valuesJson));
            return settingsOf(spec).dump();
        },
        "The JSON text of the settings a run of `experiment` with these values would have (checks them).");
    m.def(
        "models",
        [] {
            py::list out;
            for (const Model& md : models())
                out.append(modelDict(md));
            return out;
        },
        "The named models: name, description, values (JSON texts).");
    m.def("experiments", [] {
        py::list out;
        for (ExperimentKind k : allExperimentKinds())
            out.append(experimentName(k));
        return out;
    });
}

}  // namespace hexafly::python

PYBIND11_MODULE(_hexafly, m) {
    m.doc() = "hexafly's engine and lab (the Python package hexafly wraps it)";
    hexafly::python::registerErrors(m);
    hexafly::python::bindRegistry(m);
    hexafly::python::bindRuns(m);
    hexafly::python::bindSimulation(m);
    hexafly::python::bindRecordings(m);
    hexafly::python::bindEnvs(m);
}
