// seamless-qt-demo [FILE.seam...]: a grid of icons that turn into their meshes on click, and back on the
// next click (Main.qml). Without files it shows every .seam in the working directory.
#include "seamless_graphics.h"

#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QQmlApplicationEngine>
#include <QQmlContext>
#include <QQuickWindow>
#include <QUrl>
#include <QCoreApplication>

int main(int argc, char** argv) {
    seamless_use_gles_scene_graph();  // SeamlessTransition's GLES context
    QGuiApplication app(argc, argv);
    QStringList files;
    for (const QString& arg : app.arguments().mid(1)) files << QUrl::fromLocalFile(QFileInfo(arg).absoluteFilePath()).toString();
    if (files.isEmpty())
        for (const QFileInfo& f : QDir::current().entryInfoList({QStringLiteral("*.seam")}, QDir::Files))
            files << QUrl::fromLocalFile(f.absoluteFilePath()).toString();
    QQmlApplicationEngine engine;
    engine.rootContext()->setContextProperty(QStringLiteral("seamFiles"), files);
    // The module beside the installed demo (../lib/qt6/qml), else where the build put it.
    const QString installed = QCoreApplication::applicationDirPath() + QStringLiteral("/../" SEAMLESS_QML_INSTALL_DIR);
    engine.addImportPath(QDir(installed).exists(QStringLiteral("Seamless")) ? installed : QStringLiteral(SEAMLESS_QML_BUILD_DIR));
    engine.load(QUrl(QStringLiteral("qrc:/demo/Main.qml")));
    if (engine.rootObjects().isEmpty()) return 1;
    return app.exec();
}
