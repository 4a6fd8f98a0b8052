// A run's state as bytes, for checkpoints (rollback after a blow-up, --resume after a kill).
// Each class names its state members once, in a `template <class Ar> void state(Ar& ar)`
// member that calls ar(m_a, m_b, ...); the same list writes (StateWriter) and reads
// (StateReader) them, so the two directions cannot disagree. Values are stored as their
// bytes: a checkpoint is read back by the same build on the same machine (the caller checks
// a layout signature), and every double comes back bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <deque>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace hexafly {

/// A checkpoint that cannot be used: truncated, corrupt, from another build or another run.
struct CheckpointError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

template <class Ar, class T> void stateOf(Ar& ar, T& v);

class StateWriter {
public:
    static constexpr bool kLoading = false;
    void bytes(void* p, std::size_t n) { m_data.append(static_cast<const char*>(p), n); }
    template <class... T> void operator()(T&... v) { (stateOf(*this, v), ...); }
    const std::string& data() const { return m_data; }

private:
    std::string m_data;
};

class StateReader {
public:
    static constexpr bool kLoading = true;
    explicit StateReader(std::string_view data) : m_data(data) {}
    void bytes(void* p, std::size_t n) {
        if (n == 0)
            return;  // an empty vector's data() may be null; memcpy must not see it
        if (n > m_data.size() - m_pos)
            throw CheckpointError("the saved state ends too early (truncated or from another build)");
        std::memcpy(p, m_data.data() + m_pos, n);
        m_pos += n;
    }
    template <class... T> void operator()(T&... v) { (stateOf(*this, v), ...); }
    /// A count that must fit in what is left (each element takes at least one byte).
    std::size_t count(std::uint64_t n) const {
        if (n > m_data.size() - m_pos)
            throw CheckpointError("the saved state holds an impossible element count");
        return std::size_t(n);
    }
    bool atEnd() const { return m_pos == m_data.size(); }

private:
    std::string_view m_data;
    std::size_t m_pos = 0;
};

namespace detail {
template <class T, class = void> struct HasState : std::false_type {};
template <class T>
struct HasState<T, std::void_t<decltype(std::declval<T&>().state(std::declval<StateWriter&>()))>> : std::true_type {};
template <class T> struct IsSeq : std::false_type {};
template <class T, class A> struct IsSeq<std::vector<T, A>> : std::true_type {};
template <class T, class A> struct IsSeq<std::deque<T, A>> : std::true_type {};
template <class T> struct IsArray : std::false_type {};
template <class T, std::size_t N> struct IsArray<std::array<T, N>> : std::true_type {};
template <class T> struct IsOptional : std::false_type {};
template <class T> struct IsOptional<std::optional<T>> : std::true_type {};
template <class T> struct IsEigen : std::is_base_of<Eigen::PlainObjectBase<std::decay_t<T>>, std::decay_t<T>> {};

template <class Ar> std::size_t size(Ar& ar, std::size_t n) {
    std::uint64_t k = n;
    ar.bytes(&k, sizeof k);
    if constexpr (Ar::kLoading)
        return ar.count(k);
    else
        return n;
}
}  // namespace detail

/// Stores or restores one value (see the file comment for what is supported).
template <class Ar, class T> void stateOf(Ar& ar, T& v) {
    if constexpr (detail::HasState<T>::value) {
        v.state(ar);
    } else if constexpr (detail::IsEigen<T>::value) {
        Eigen::Index rows = v.rows(), cols = v.cols();
        ar.bytes(&rows, sizeof rows);
        ar.bytes(&cols, sizeof cols);
        if constexpr (Ar::kLoading) {
            if (rows < 0 || cols < 0 || ar.count(std::uint64_t(rows) * std::uint64_t(cols)) != std::size_t(rows * cols))
                throw CheckpointError("the saved state holds an impossible matrix size");
            if ((T::RowsAtCompileTime != Eigen::Dynamic && rows != T::RowsAtCompileTime) ||
                (T::ColsAtCompileTime != Eigen::Dynamic && cols != T::ColsAtCompileTime))
                throw CheckpointError("the saved state holds a matrix of another size");
            v.resize(rows, cols);
        }
        ar.bytes(v.data(), sizeof(typename T::Scalar) * std::size_t(rows * cols));
    } else if constexpr (std::is_same_v<T, std::string>) {
        const std::size_t n = detail::size(ar, v.size());
        if constexpr (Ar::kLoading)
            v.resize(n);
        ar.bytes(v.data(), n);
    } else if constexpr (std::is_same_v<T, std::mt19937_64>) {
        std::string text;
        if constexpr (!Ar::kLoading) {
            std::ostringstream s;
            s << v;
            text = s.str();
        }
        stateOf(ar, text);
        if constexpr (Ar::kLoading) {
            std::istringstream s(text);
            s >> v;
            if (!s)
                throw CheckpointError("the saved state holds an unreadable random generator");
        }
    } else if constexpr (detail::IsSeq<T>::value) {
        const std::size_t n = detail::size(ar, v.size());
        if constexpr (Ar::kLoading)
            v.resize(n);
        for (auto& e : v)
            stateOf(ar, e);
    } else if constexpr (detail::IsOptional<T>::value) {
        bool has = v.has_value();
        ar.bytes(&has, sizeof has);
        if constexpr (Ar::kLoading) {
            if (has)
                v.emplace();
            else
                v.reset();
        }
        if (has)
            stateOf(ar, *v);
    } else if constexpr (std::is_trivially_copyable_v<T>) {
        ar.bytes(&v, sizeof v);
    } else if constexpr (detail::IsArray<T>::value) {
        for (auto& e : v)
            stateOf(ar, e);
    } else {
        static_assert(detail::HasState<T>::value, "no way to store this type's state");
    }
}

/// A 64-bit FNV-1a hash (checkpoint checksums, layout signatures).
std::uint64_t fnv1a64(std::string_view data, std::uint64_t h = 1469598103934665603ull);

}  // namespace hexafly
