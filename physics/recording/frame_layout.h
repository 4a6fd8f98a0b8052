// The channels of a hexafly recording (docs/FORMATS.md "Recordings"), in one place: the
// writer fills a frame from a simulation step and the reader turns a frame back into the
// snapshot and the sample the workbench draws, both through this layout.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "physics/recording/plot_samples.h"
#include "physics/snapshot.h"

namespace hexafly {

class FrameLayout {
public:
    /// links: the robot's link names (description order); rays: head rays.
    FrameLayout(const std::vector<std::string>& links, std::size_t rays);
    /// The layout a recording's channel list describes (RecordingFileError-free: throws
    /// std::invalid_argument naming the first missing channel).
    static FrameLayout fromChannels(const std::vector<std::string>& channels);

    const std::vector<std::string>& channels() const { return m_names; }
    /// Per channel: 0 (exact float32: the plots' values, the body's position) or the grid of
    /// a geometric channel (link poses, feet, centre of mass, rays: 1/1024 mm; quaternion
    /// components 2^-15; joint angles 1/128 deg; foot forces 1/8 nN).
    std::vector<double> quanta() const;
    std::size_t linkCount() const { return m_links; }
    std::size_t rayCount() const { return m_rays; }

    /// One frame: the snapshot, its plot sample (vRef, turning), the learning iterations done.
    std::vector<float> encode(const SimSnapshot& s, const SimSample& smp, int iterations) const;
    /// Back (values as float32 held them); bodyLengthMm is the recording header's.
    void decode(const float* v, double dt, double bodyLengthMm, SimSnapshot* s, SimSample* smp, int* iterations) const;

private:
    std::vector<std::string> m_names;
    std::size_t m_links = 0, m_rays = 0;
};

}  // namespace hexafly
