// The container of a recording (docs/FORMATS.md "Recordings"): a JSON header naming the
// channels, then self-checking blocks of frames. A frame is one float32 per channel; a block
// holds up to a few hundred frames, stored per channel as 32-bit words in byte planes,
// deflated, with a CRC-32, and the events (JSON objects) that happened during it. A channel's
// word is its value's bits XOR the previous frame's (exact), or, for a channel with a
// quantum q > 0, the change of round(value / q) since the previous frame, zigzag-coded
// (positions on a fine grid compress several times better). The file grows in a part file (io/part_file.h), a block at
// a time, each flushed: a killed run leaves every block it completed readable. What the channels and events mean is the
// caller's (physics/recording/).
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/part_file.h"

namespace hexafly {

/// A recording that cannot be read: the message names the file and the problem.
struct RecordingFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

inline constexpr int kRecordingFormatVersion = 1;

class RecordingWriter {
public:
    /// header: any JSON object; the writer adds "format", "version", "channels" and "quanta"
    /// (one per channel, 0: exact; empty: all exact).
    RecordingWriter(const std::filesystem::path& target, nlohmann::json header,
                    const std::vector<std::string>& channels, PartFile::Open how, std::vector<double> quanta = {},
                    int framesPerBlock = 250);
    /// Appends a frame (one value per channel; std::invalid_argument otherwise).
    void frame(const std::vector<float>& values);
    /// An event during the current block (an object; "t" by convention).
    void event(const nlohmann::json& e);
    /// Writes the frames and events held so far as a block (none: nothing) and flushes it.
    void endBlock();
    /// Ends the last block and renames the file into place.
    void commit();
    std::uint64_t framesWritten() const { return m_framesWritten; }
    std::uint64_t bytes() const { return m_bytes; }
    const PartFile& file() const { return m_file; }

    /// Checkpoint state: saving ends the current block first; loading cuts the file back to
    /// the length it had then.
    template <class Ar> void state(Ar& ar) {
        if constexpr (!Ar::kLoading)
            endBlock();
        ar(m_bytes, m_framesWritten);
        if constexpr (Ar::kLoading) {
            m_values.clear();
            m_events.clear();
            m_frames = 0;
            m_file.truncate(m_bytes);
        }
    }

private:
    PartFile m_file;
    std::size_t m_channels;
    std::vector<double> m_quanta;
    int m_framesPerBlock;
    std::vector<float> m_values;  ///< frame-major, the current block
    int m_frames = 0;
    std::vector<nlohmann::json> m_events;
    std::uint64_t m_bytes = 0, m_framesWritten = 0;
};

/// A recording read into memory: the header, every channel's values, the events.
struct RecordingData {
    std::filesystem::path file;
    nlohmann::json header;
    std::vector<std::string> channels;
    std::vector<double> quanta;               ///< per channel; 0: exact
    std::vector<std::vector<float>> columns;  ///< [channel][frame]
    std::vector<nlohmann::json> events;
    std::size_t blocks = 0;
    /// Set when the file ends inside a block or a block is corrupt (a killed run): what was
    /// read up to there is kept, and this says where it stopped.
    std::string truncated;

    std::size_t frames() const { return columns.empty() ? 0 : columns.front().size(); }
    /// The index of a channel; RecordingFileError naming the file when it is missing.
    std::size_t channel(const std::string& name) const;
    bool hasChannel(const std::string& name) const;
};

/// Reads a recording (or the part file a killed run left). Throws RecordingFileError.
RecordingData readRecording(const std::filesystem::path& file);
/// The same from the file's bytes; `file` names it in the messages.
RecordingData parseRecording(const std::string& bytes, const std::filesystem::path& file);

/// Encodes/decodes one block's values (exposed for tests): frame-major values in, the
/// byte-plane layout out, and back. One quantum per channel (0: exact).
std::string encodeBlockValues(const std::vector<float>& frameMajor, const std::vector<double>& quanta);
std::vector<float> decodeBlockValues(const std::string& bytes, const std::vector<double>& quanta, std::size_t frames);

}  // namespace hexafly
