// seamless-qt-demo [FILE.seam...]: a grid of icons that turn into their meshes on click, and back on the
// next click (Main.qml). Without files it shows every .seam in the working directory.
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QQmlApplicationEngine>
#include <QQmlContext>
#include <QQuickWindow>
#include <QSurfaceFormat>
#include <QUrl>
#include <QCoreApplication>

int main(int argc, char** argv) {
    // SeamlessTransition draws with GLES through the scene graph's OpenGL context: an OpenGL ES 3 one
    // (docs/runtime.md, "In Qt Quick").
    QQuickWindow::setGraphicsApi(QSGRendererInterface::OpenGL);
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setRenderableType(QSurfaceFormat::OpenGLES);
    format.setVersion(3, 0);
    QSurfaceFormat::setDefaultFormat(format);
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
