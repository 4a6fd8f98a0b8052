// Qt's mouse and wheel events as operations on the OSG renderer (device pixels, top-left
// origin; OSG's buttons 1 left, 2 middle, 3 right), posted like any other change to the view.
#pragma once

#include <functional>

#include <QMouseEvent>
#include <QWheelEvent>

#include "widgets/scene/osg_renderer.h"

namespace hexafly {

enum class MouseKind { Press, Release, Move };

inline int osgButton(Qt::MouseButton b) {
    switch (b) {
    case Qt::LeftButton: return 1;
    case Qt::MiddleButton: return 2;
    case Qt::RightButton: return 3;
    default: return 0;
    }
}

inline std::function<void(OsgRenderer&)> mouseOp(const QMouseEvent* e, double dpr, MouseKind kind) {
    const float x = float(e->localPos().x() * dpr), y = float(e->localPos().y() * dpr);
    const int button = osgButton(e->button());
    return [x, y, button, kind](OsgRenderer& r) {
        switch (kind) {
        case MouseKind::Press: r.press(x, y, button); break;
        case MouseKind::Release: r.release(x, y, button); break;
        case MouseKind::Move: r.move(x, y); break;
        }
    };
}

inline std::function<void(OsgRenderer&)> wheelOp(const QWheelEvent* e) {
    const bool up = e->angleDelta().y() > 0;
    return [up](OsgRenderer& r) { r.scroll(up); };
}

}  // namespace hexafly
