#include "core/io/recording_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <zlib.h>

namespace hexafly {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'H', 'X', 'F', 'L', 'Y', 'R', 'E', 'C'};
constexpr char kBlockTag[4] = {'H', 'X', 'B', 'K'};
constexpr std::uint32_t kMaxHeaderBytes = 64u << 20;
constexpr std::uint32_t kMaxBlockBytes = 512u << 20;
constexpr std::size_t kMaxChannels = 100000;

void putU32(std::string& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k)
        out.push_back(char((v >> (8 * k)) & 0xff));
}

std::uint32_t getU32(const char* p) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k)
        v |= std::uint32_t(static_cast<unsigned char>(p[k])) << (8 * k);
    return v;
}

std::uint32_t bitsOf(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, 4);
    return b;
}

std::string deflateBytes(const std::string& raw) {
    uLongf size = compressBound(uLong(raw.size()));
    std::string out(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                  uLong(raw.size()), 6) != Z_OK)
        throw std::runtime_error("recording: deflate failed");
    out.resize(size);
    return out;
}

}  // namespace

namespace {

// A quantised value as an integer (NaN and values off the int32 range: the sentinel).
constexpr std::int32_t kNotANumber = std::numeric_limits<std::int32_t>::min();

std::int32_t quantised(float v, double q) {
    const double x = std::round(double(v) / q);
    return std::isfinite(x) && x > -2147483647.0 && x < 2147483647.0 ? std::int32_t(x) : kNotANumber;
}

float unquantised(std::int32_t i, double q) {
    return i == kNotANumber ? std::numeric_limits<float>::quiet_NaN() : float(double(i) * q);
}

// The word of a value given the previous value's state (bits or integer).
std::uint32_t wordOf(float v, double q, std::uint32_t& prev) {
    if (q > 0) {
        const auto i = std::uint32_t(quantised(v, q));
        const auto d = std::int32_t(i - prev);  // wraps
        prev = i;
        return (std::uint32_t(d) << 1) ^ std::uint32_t(d >> 31);  // zigzag
    }
    const std::uint32_t b = bitsOf(v);
    const std::uint32_t x = b ^ prev;
    prev = b;
    return x;
}

float valueOf(std::uint32_t w, double q, std::uint32_t& prev) {
    if (q > 0) {
        const std::uint32_t d = (w >> 1) ^ (0u - (w & 1u));
        prev += d;
        return unquantised(std::int32_t(prev), q);
    }
    prev ^= w;
    float f;
    std::memcpy(&f, &prev, 4);
    return f;
}

}  // namespace

std::string encodeBlockValues(const std::vector<float>& v, const std::vector<double>& quanta) {
    const std::size_t channels = quanta.size();
    const std::size_t frames = channels ? v.size() / channels : 0;
    const std::size_t n = v.size();
    std::string out(n * 4, '\0');
    std::size_t k = 0;  // value index in channel-major order
    for (std::size_t c = 0; c < channels; ++c) {
        std::uint32_t prev = 0;
        for (std::size_t f = 0; f < frames; ++f, ++k) {
            const std::uint32_t x = wordOf(v[f * channels + c], quanta[c], prev);
            for (int plane = 0; plane < 4; ++plane)
                out[std::size_t(plane) * n + k] = char((x >> (8 * plane)) & 0xff);
        }
    }
    return out;
}

std::vector<float> decodeBlockValues(const std::string& bytes, const std::vector<double>& quanta, std::size_t frames) {
    const std::size_t channels = quanta.size();
    const std::size_t n = channels * frames;
    if (bytes.size() < n * 4)
        throw std::invalid_argument("recording block: fewer value bytes than frames x channels");
    std::vector<float> v(n);
    std::size_t k = 0;
    for (std::size_t c = 0; c < channels; ++c) {
        std::uint32_t prev = 0;
        for (std::size_t f = 0; f < frames; ++f, ++k) {
            std::uint32_t x = 0;
            for (int plane = 0; plane < 4; ++plane)
                x |= std::uint32_t(static_cast<unsigned char>(bytes[std::size_t(plane) * n + k])) << (8 * plane);
            v[f * channels + c] = valueOf(x, quanta[c], prev);
        }
    }
    return v;
}

RecordingWriter::RecordingWriter(const fs::path& target, nlohmann::json header,
                                 const std::vector<std::string>& channels, PartFile::Open how,
                                 std::vector<double> quanta, int framesPerBlock)
    : m_file(target, how), m_channels(channels.size()), m_quanta(std::move(quanta)),
      m_framesPerBlock(std::max(1, framesPerBlock)) {
    if (channels.empty() || channels.size() > kMaxChannels)
        throw std::invalid_argument("recording: 1.." + std::to_string(kMaxChannels) + " channels");
    if (m_quanta.empty())
        m_quanta.assign(m_channels, 0.0);
    if (m_quanta.size() != m_channels)
        throw std::invalid_argument("recording: one quantum per channel");
    for (double q : m_quanta)
        if (!std::isfinite(q) || q < 0)
            throw std::invalid_argument("recording: quanta must be finite and >= 0");
    if (how == PartFile::Open::Resume)
        return;  // the checkpoint's state() cuts the file back to where it was
    header["format"] = "hexafly-recording";
    header["version"] = kRecordingFormatVersion;
    header["channels"] = channels;
    header["quanta"] = m_quanta;
    const std::string text = header.dump();
    std::string head(kMagic, sizeof kMagic);
    putU32(head, std::uint32_t(text.size()));
    m_file.append(head + text);
    m_bytes = m_file.flush();
}

void RecordingWriter::frame(const std::vector<float>& values) {
    if (values.size() != m_channels)
        throw std::invalid_argument("recording: a frame of " + std::to_string(values.size()) + " values for " +
                                    std::to_string(m_channels) + " channels");
    m_values.insert(m_values.end(), values.begin(), values.end());
    if (++m_frames >= m_framesPerBlock)
        endBlock();
}

void RecordingWriter::event(const nlohmann::json& e) {
    m_events.push_back(e);
}

void RecordingWriter::endBlock() {
    if (m_frames == 0 && m_events.empty())
        return;
    std::string raw = encodeBlockValues(m_values, m_quanta);
    raw += nlohmann::json(m_events).dump();
    const std::string packed = deflateBytes(raw);
    std::string block(kBlockTag, sizeof kBlockTag);
    putU32(block, std::uint32_t(m_frames));
    putU32(block, std::uint32_t(raw.size()));
    putU32(block, std::uint32_t(packed.size()));
    putU32(block, std::uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(packed.data()), uInt(packed.size()))));
    m_file.append(block + packed);
    m_bytes = m_file.flush();
    m_framesWritten += std::uint64_t(m_frames);
    m_values.clear();
    m_events.clear();
    m_frames = 0;
}

void RecordingWriter::commit() {
    endBlock();
    m_file.commit();
}

std::size_t RecordingData::channel(const std::string& name) const {
    const auto it = std::find(channels.begin(), channels.end(), name);
    if (it == channels.end())
        throw RecordingFileError(file.string() + ": the recording has no channel \"" + name + "\"");
    return std::size_t(it - channels.begin());
}

bool RecordingData::hasChannel(const std::string& name) const {
    return std::find(channels.begin(), channels.end(), name) != channels.end();
}

namespace {

// One block at `pos` of the file's bytes, appended to d; false (d.truncated set) when it is
// incomplete or corrupt.
bool readBlock(const std::string& all, std::size_t& pos, RecordingData& d) {
    const std::size_t left = all.size() - pos;
    std::ostringstream where;
    where << "block " << d.blocks + 1 << " at byte " << pos;
    if (left < 20 || std::memcmp(all.data() + pos, kBlockTag, 4) != 0) {
        d.truncated = where.str() + (left < 20 ? ": the file ends inside it" : ": no block tag");
        return false;
    }
    const char* p = all.data() + pos + 4;
    const std::uint32_t frames = getU32(p), rawSize = getU32(p + 4), packedSize = getU32(p + 8), crc = getU32(p + 12);
    const std::size_t valueBytes = std::size_t(frames) * d.channels.size() * 4;
    if (rawSize > kMaxBlockBytes || packedSize > kMaxBlockBytes || valueBytes > rawSize) {
        d.truncated = where.str() + ": impossible sizes";
        return false;
    }
    if (left - 20 < packedSize) {
        d.truncated = where.str() + ": the file ends inside it";
        return false;
    }
    const auto* packed = reinterpret_cast<const Bytef*>(all.data() + pos + 20);
    if (std::uint32_t(crc32(0L, packed, uInt(packedSize))) != crc) {
        d.truncated = where.str() + ": CRC mismatch";
        return false;
    }
    std::string raw(rawSize, '\0');
    uLongf got = rawSize;
    if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &got, packed, packedSize) != Z_OK || got != rawSize) {
        d.truncated = where.str() + ": cannot be inflated";
        return false;
    }
    nlohmann::json events = nlohmann::json::parse(raw.begin() + long(valueBytes), raw.end(), nullptr, false);
    if (!events.is_array()) {
        d.truncated = where.str() + ": its events are not a JSON array";
        return false;
    }
    const std::vector<float> v = decodeBlockValues(raw, d.quanta, frames);
    for (std::size_t c = 0; c < d.channels.size(); ++c)
        for (std::size_t f = 0; f < frames; ++f)
            d.columns[c].push_back(v[f * d.channels.size() + c]);
    for (auto& e : events)
        d.events.push_back(std::move(e));
    ++d.blocks;
    pos += 20 + packedSize;
    return true;
}

}  // namespace

RecordingData readRecording(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in || fs::is_directory(file))
        throw RecordingFileError(file.string() + ": cannot open the recording");
    std::ostringstream buf;
    buf << in.rdbuf();
    return parseRecording(buf.str(), file);
}

RecordingData parseRecording(const std::string& all, const fs::path& file) {
    RecordingData d;
    d.file = file;
    if (all.size() < 12 || std::memcmp(all.data(), kMagic, sizeof kMagic) != 0)
        throw RecordingFileError(file.string() + ": not a hexafly recording (no HXFLYREC signature)");
    const std::uint32_t headerBytes = getU32(all.data() + 8);
    if (headerBytes > kMaxHeaderBytes || 12 + std::size_t(headerBytes) > all.size())
        throw RecordingFileError(file.string() + ": the header is truncated");
    d.header = nlohmann::json::parse(all.begin() + 12, all.begin() + 12 + headerBytes, nullptr, false);
    if (!d.header.is_object() || !d.header["format"].is_string() ||
        d.header["format"].get<std::string>() != "hexafly-recording")
        throw RecordingFileError(file.string() + ": the header is not a hexafly recording's");
    if (!d.header["version"].is_number_integer() || d.header["version"].get<int>() != kRecordingFormatVersion)
        throw RecordingFileError(file.string() + ": recording version " + d.header["version"].dump() +
                                 ", this build reads version " + std::to_string(kRecordingFormatVersion));
    const nlohmann::json& ch = d.header["channels"];
    if (!ch.is_array() || ch.empty() || ch.size() > kMaxChannels)
        throw RecordingFileError(file.string() + ": header field \"channels\" must list 1.." +
                                 std::to_string(kMaxChannels) + " names");
    for (const auto& c : ch) {
        if (!c.is_string())
            throw RecordingFileError(file.string() + ": header field \"channels\" holds a non-string");
        d.channels.push_back(c.get<std::string>());
    }
    const nlohmann::json& q = d.header["quanta"];
    if (!q.is_array() || q.size() != d.channels.size())
        throw RecordingFileError(file.string() + ": header field \"quanta\" must hold one number per channel");
    for (const auto& x : q) {
        if (!x.is_number() || !std::isfinite(x.get<double>()) || x.get<double>() < 0)
            throw RecordingFileError(file.string() + ": header field \"quanta\" holds a value that is not >= 0");
        d.quanta.push_back(x.get<double>());
    }
    d.columns.resize(d.channels.size());
    std::size_t pos = 12 + headerBytes;
    while (pos < all.size() && readBlock(all, pos, d)) {
    }
    return d;
}

}  // namespace hexafly
