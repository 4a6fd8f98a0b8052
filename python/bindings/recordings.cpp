// read_recording(): a recording (docs/FORMATS.md "Recordings") as numpy arrays, one per
// channel, with its header and events.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/io/recording_file.h"
#include "physics/recording/recording_reader.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace hexafly::python {

namespace {

py::dict readRecordingDict(const std::string& fileOrFolder) {
    std::filesystem::path file = fileOrFolder;
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
        file = Recording::findIn(file);
    RecordingData d;
    {
        py::gil_scoped_release nogil;
        d = readRecording(file);
    }
    py::dict channels;
    for (std::size_t c = 0; c < d.channels.size(); ++c) {
        const std::vector<float>& col = d.columns[c];
        py::array_t<float> a(py::ssize_t(col.size()));
        std::copy(col.begin(), col.end(), a.mutable_data());
        channels[py::str(d.channels[c])] = std::move(a);
    }
    py::list events;
    for (const nlohmann::json& e : d.events)
        events.append(e.dump());
    py::dict out;
    out["file"] = d.file.string();
    out["header"] = d.header.dump();
    out["channels"] = channels;
    out["events"] = events;
    out["truncated"] = d.truncated;
    return out;
}

}  // namespace

void bindRecordings(py::module_& m) {
    m.def("read_recording", &readRecordingDict, py::arg("file_or_folder"));
}

}  // namespace hexafly::python
