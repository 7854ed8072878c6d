// seamless_graphics.h: what an application using SeamlessTransition calls before its QGuiApplication:
// Qt Quick on the OpenGL backend of its RHI with an OpenGL ES 3 context, the context the item's GLES
// renderer draws in (docs/runtime.md, "In Qt Quick"). Header-only, so that any host can take it.
#pragma once

#include <QQuickWindow>
#include <QSGRendererInterface>
#include <QSurfaceFormat>

inline void seamless_use_gles_scene_graph() {
    QQuickWindow::setGraphicsApi(QSGRendererInterface::OpenGL);
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setRenderableType(QSurfaceFormat::OpenGLES);
    format.setVersion(3, 0);
    QSurfaceFormat::setDefaultFormat(format);
}
