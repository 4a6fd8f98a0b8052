// A physics pose as an OSG matrix (OSG multiplies row vectors: m(i, j) = R(j, i)).
#pragma once

#include <osg/Matrix>

#include "physics/robot_description.h"

namespace hexafly {

inline osg::Matrix toOsg(const Pose& p) {
    osg::Matrix m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m(i, j) = p.rot(j, i);
    m(3, 0) = p.xyz.x();
    m(3, 1) = p.xyz.y();
    m(3, 2) = p.xyz.z();
    m(0, 3) = m(1, 3) = m(2, 3) = 0;
    m(3, 3) = 1;
    return m;
}

}  // namespace hexafly
