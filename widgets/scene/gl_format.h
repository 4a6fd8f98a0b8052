// The OpenGL format every GUI benchmark sets before its QApplication: OSG is a fixed-function
// GL2 build and needs a compatibility context (as app/main.cpp sets for the workbench).
#pragma once

#include <QSurfaceFormat>

inline void useCompatibilityGlFormat() {
    QSurfaceFormat fmt;
    fmt.setDepthBufferSize(24);
    fmt.setProfile(QSurfaceFormat::CompatibilityProfile);
    QSurfaceFormat::setDefaultFormat(fmt);
}
