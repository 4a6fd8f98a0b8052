#include "physics/recording/frame_layout.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <Eigen/Geometry>

#include "physics/hexapod.h"

namespace hexafly {

namespace {

constexpr const char* kScalars[] = {
    "step_hi", "step_lo",    "x",     "y",     "z",     "contact_bits", "stance_bits",  "held_bits", "upright",
    "turning", "iterations", "v_ref", "phi2",  "phi3",  "heading_deg",  "roll_deg",     "pitch_deg", "body.vx",
    "body.vy", "body.vz",    "com.x", "com.y", "com.z", "margin_mm",    "contact_count"};
constexpr std::size_t kScalarCount = sizeof kScalars / sizeof kScalars[0];
constexpr const char* kPoseParts[] = {".x", ".y", ".z", ".qw", ".qx", ".qy", ".qz"};

// Everything before the links: the scalars, the cells, the motor neurons, feet and joints.
std::vector<std::string> fixedChannels() {
    std::vector<std::string> n(std::begin(kScalars), std::end(kScalars));
    for (int c = 0; c < kCommandCells; ++c) {
        n.push_back("cell" + std::to_string(c + 1) + ".x1");
        n.push_back("cell" + std::to_string(c + 1) + ".x2");
    }
    for (LegId leg : kAllLegs)
        n.push_back(legName(leg) + std::string(".coxa_x1"));
    for (LegId leg : kAllLegs)
        n.push_back(legName(leg) + std::string(".double_x1"));
    for (LegId leg : kAllLegs)
        for (const char* a : {".foot_x", ".foot_y", ".foot_z"})
            n.push_back(legName(leg) + std::string(a));
    for (LegId leg : kAllLegs)
        for (const char* a : {".force_x", ".force_y", ".force_z"})
            n.push_back(legName(leg) + std::string(a));
    for (const std::string& j : jointChannelNames())
        n.push_back(j + ".angle_deg");
    return n;
}

int bitsOf(const std::array<bool, kLegCount>& b) {
    int v = 0;
    for (int k = 0; k < kLegCount; ++k)
        v |= b[k] ? 1 << k : 0;
    return v;
}

// A recorded integer (a file may hold anything: not finite or huge reads as 0).
int intOf(double v) {
    return std::isfinite(v) && std::fabs(v) < 1e9 ? int(v) : 0;
}

std::array<bool, kLegCount> boolsOf(float v) {
    const int b = intOf(v);
    std::array<bool, kLegCount> out{};
    for (int k = 0; k < kLegCount; ++k)
        out[k] = (b >> k) & 1;
    return out;
}

}  // namespace

FrameLayout::FrameLayout(const std::vector<std::string>& links, std::size_t rays)
    : m_names(fixedChannels()), m_links(links.size()), m_rays(rays) {
    for (const std::string& l : links)
        for (const char* p : kPoseParts)
            m_names.push_back("link." + l + p);
    for (std::size_t r = 0; r < rays; ++r)
        m_names.push_back("ray" + std::to_string(r + 1) + "_mm");
}

std::vector<double> FrameLayout::quanta() const {
    auto ends = [](const std::string& n, const char* tail) {
        const std::size_t t = std::strlen(tail);
        return n.size() >= t && n.compare(n.size() - t, t, tail) == 0;
    };
    std::vector<double> q;
    for (const std::string& n : m_names) {
        const bool link = n.rfind("link.", 0) == 0;
        if (link && (ends(n, ".qw") || ends(n, ".qx") || ends(n, ".qy") || ends(n, ".qz")))
            q.push_back(1.0 / 32768);
        else if (link || n.rfind("com.", 0) == 0 || n.rfind("ray", 0) == 0 || ends(n, ".foot_x") ||
                 ends(n, ".foot_y") || ends(n, ".foot_z"))
            q.push_back(1.0 / 1024);
        else if (ends(n, ".angle_deg"))
            q.push_back(1.0 / 128);
        else if (ends(n, ".force_x") || ends(n, ".force_y") || ends(n, ".force_z"))
            q.push_back(1.0 / 8);
        else
            q.push_back(0.0);
    }
    return q;
}

FrameLayout FrameLayout::fromChannels(const std::vector<std::string>& channels) {
    const std::vector<std::string> fixed = fixedChannels();
    for (std::size_t k = 0; k < fixed.size(); ++k)
        if (k >= channels.size() || channels[k] != fixed[k])
            throw std::invalid_argument("channel " + std::to_string(k + 1) + " must be \"" + fixed[k] + "\"");
    std::vector<std::string> links;
    std::size_t k = fixed.size();
    for (; k + 7 <= channels.size() && channels[k].rfind("link.", 0) == 0; k += 7) {
        const std::string& c = channels[k];
        if (c.size() < 7 || c.compare(c.size() - 2, 2, ".x") != 0)
            throw std::invalid_argument("channel " + std::to_string(k + 1) + " (\"" + c + "\") must be a link's .x");
        links.push_back(c.substr(5, c.size() - 7));
    }
    if (links.empty())
        throw std::invalid_argument("the recording has no link poses");
    const std::size_t rays = channels.size() - k;
    FrameLayout layout(links, rays);
    if (layout.m_names != channels)
        throw std::invalid_argument("the channels after the fixed ones are not 7 per link and then rays");
    return layout;
}

std::vector<float> FrameLayout::encode(const SimSnapshot& s, const SimSample& smp, int iterations) const {
    if (s.links.size() != m_links || s.rayDistance.size() != m_rays)
        throw std::invalid_argument("recording: a snapshot of another robot");
    std::vector<float> v;
    v.reserve(m_names.size());
    auto put = [&](double x) { v.push_back(float(x)); };
    put(double(s.step >> 16));
    put(double(s.step & 0xffff));
    for (int k = 0; k < 3; ++k)
        put(s.body.xyz(k));
    put(bitsOf(s.footContact));
    put(bitsOf(s.stanceCommanded));
    put(bitsOf(s.footHeld));
    put(s.upright ? 1 : 0);
    put(smp.turning);
    put(iterations);
    put(smp.vRef);
    put(s.phi2);
    put(s.phi3);
    put(s.headingDeg);
    put(s.rollDeg);
    put(s.pitchDeg);
    for (int k = 0; k < 3; ++k)
        put(s.bodyVelocity(k));
    for (int k = 0; k < 3; ++k)
        put(s.centreOfMass(k));
    put(s.stabilityMarginMm);
    put(s.contactCount);
    for (int c = 0; c < kCommandCells; ++c) {
        put(smp.cellX1[c]);
        put(smp.cellX2[c]);
    }
    for (double x : smp.legX1)
        put(x);
    for (double x : smp.doubleX1)
        put(x);
    for (const auto& f : s.footPosition)
        for (int k = 0; k < 3; ++k)
            put(f(k));
    for (const auto& f : s.footForce)
        for (int k = 0; k < 3; ++k)
            put(f(k));
    for (double a : s.jointAngleDeg)
        put(a);
    for (const Pose& p : s.links) {
        const Eigen::Quaterniond q(p.rot);
        for (int k = 0; k < 3; ++k)
            put(p.xyz(k));
        put(q.w());
        put(q.x());
        put(q.y());
        put(q.z());
    }
    for (double r : s.rayDistance)
        put(r);
    return v;
}

void FrameLayout::decode(const float* v, double dt, double bodyLengthMm, SimSnapshot* s, SimSample* smp,
                         int* iterations) const {
    std::size_t k = 0;
    auto get = [&]() { return double(v[k++]); };
    const double hi = get(), lo = get();
    if (!(hi >= 0 && hi < 16777216.0 && lo >= 0 && lo < 65536.0))
        throw std::invalid_argument("a frame's step_hi/step_lo is out of range");
    s->step = std::int64_t(hi) * 65536 + std::int64_t(lo);
    s->time = double(s->step) * dt;
    s->bodyLengthMm = bodyLengthMm;
    Eigen::Vector3d body;
    for (int a = 0; a < 3; ++a)
        body(a) = get();
    s->footContact = boolsOf(float(get()));
    s->stanceCommanded = boolsOf(float(get()));
    s->footHeld = boolsOf(float(get()));
    s->upright = get() != 0;
    smp->turning = intOf(get());
    *iterations = intOf(get());
    smp->vRef = get();
    s->phi2 = get();
    s->phi3 = get();
    s->headingDeg = get();
    s->rollDeg = get();
    s->pitchDeg = get();
    for (int a = 0; a < 3; ++a)
        s->bodyVelocity(a) = get();
    for (int a = 0; a < 3; ++a)
        s->centreOfMass(a) = get();
    s->stabilityMarginMm = get();
    s->contactCount = intOf(get());
    for (int c = 0; c < kCommandCells; ++c) {
        smp->cellX1[c] = get();
        smp->cellX2[c] = get();
        s->commandCells[c] = Vec2(smp->cellX1[c], smp->cellX2[c]);
    }
    for (double& x : smp->legX1)
        x = get();
    for (double& x : smp->doubleX1)
        x = get();
    for (auto& f : s->footPosition)
        for (int a = 0; a < 3; ++a)
            f(a) = get();
    for (auto& f : s->footForce)
        for (int a = 0; a < 3; ++a)
            f(a) = get();
    for (double& a : s->jointAngleDeg)
        a = get();
    s->links.resize(m_links);
    for (Pose& p : s->links) {
        for (int a = 0; a < 3; ++a)
            p.xyz(a) = get();
        const double w = get(), x = get(), y = get(), z = get();
        p.rot = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
    }
    s->rayDistance.resize(m_rays);
    for (double& r : s->rayDistance)
        r = get();
    if (!s->links.empty())
        s->body = s->links.front();
    s->body.xyz = body;
    smp->t = s->time;
    smp->contact = s->footContact;
    smp->stanceCommanded = s->stanceCommanded;
    smp->x = s->body.xyz.x();
    smp->y = s->body.xyz.y();
    smp->phi2 = s->phi2;
    smp->phi3 = s->phi3;
}

}  // namespace hexafly
