// The QML type SeamlessTransition (qt/) in a real window (Xvfb, Mesa): its frames at progress 0, 0.5 and 1
// against seamless-play's of the same file and size (PSNR >= 30 dB over the item), its errors (the
// reader's and the renderer's) through status and errorString, the demo (qt/demo/Main.qml): a click on an
// icon plays it to its end, and the QML snippet of docs/runtime.md ("In Qt Quick"), read from there: it
// loads, shows the image and plays on a tap.
// Files are made by the ctest driver (run_qt_test.sh) in SEAMLESS_QT_WORK: cross.seam, truncated.seam,
// newer_major.seam, wrong_size.seam, play_t0.png, play_t0.5.png, play_t1.png.
#include "seamless_graphics.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QGuiApplication>
#include <QSignalSpy>
#include <QImage>
#include <QQmlApplicationEngine>
#include <QQmlComponent>
#include <QQmlContext>
#include <QQuickItem>
#include <QQuickView>
#include <QQuickWindow>
#include <QTest>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace {

QString work(const char* name) { return QString::fromLocal8Bit(std::getenv("SEAMLESS_QT_WORK")) + "/" + name; }

// PSNR of two images' RGB over all pixels; -1 when the sizes differ.
double psnr(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) return -1;
    const QImage x = a.convertToFormat(QImage::Format_RGB888), y = b.convertToFormat(QImage::Format_RGB888);
    double sum = 0;
    for (int r = 0; r < x.height(); ++r) {
        const uchar* p = x.constScanLine(r);
        const uchar* q = y.constScanLine(r);
        for (int i = 0; i < 3 * x.width(); ++i) sum += double(p[i] - q[i]) * (p[i] - q[i]);
    }
    const double mse = sum / (3.0 * x.width() * x.height());
    return mse == 0 ? 99 : 10 * std::log10(255.0 * 255.0 / mse);
}

// A 256 x 256 window showing one SeamlessTransition on white, from a QML file written beside the others.
std::unique_ptr<QQuickView> view_of(const QString& file) {
    const QString qml = work("item.qml");
    QFile out(qml);
    EXPECT_TRUE(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
    out.write("import QtQuick\nimport Seamless\nRectangle {\n  width: 256; height: 256; color: \"white\"\n"
              "  SeamlessTransition { objectName: \"item\"; anchors.fill: parent; source: \"" +
              QUrl::fromLocalFile(file).toString().toUtf8() + "\" }\n}\n");
    out.close();
    auto view = std::make_unique<QQuickView>();
    view->engine()->addImportPath(QStringLiteral(SEAMLESS_QML_IMPORT_DIR));
    view->setColor(Qt::white);
    view->setSource(QUrl::fromLocalFile(qml));
    EXPECT_EQ(view->status(), QQuickView::Ready) << (view->errors().isEmpty() ? "" : view->errors().first().toString().toStdString());
    view->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(view.get()));
    return view;
}

// Spins the event loop until `done` or `ms` milliseconds pass; `done`'s last value.
template <typename Done>
bool wait_until(Done done, int ms) {
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < ms) QTest::qWait(10);
    return done();
}

// The visual descendant of `root` named `name` (delegates are visual children, not QObject ones).
QQuickItem* find_item(QQuickItem* root, const QString& name) {
    if (root->objectName() == name) return root;
    for (QQuickItem* child : root->childItems())
        if (QQuickItem* found = find_item(child, name)) return found;
    return nullptr;
}

QQuickItem* item_of(QQuickView& view) { return view.rootObject()->findChild<QQuickItem*>(QStringLiteral("item")); }

// The first ```qml block after the marker comment naming QtItem.DocsSnippetPlays in docs/runtime.md, as
// written there; empty when the marker or the block is missing.
QByteArray docs_snippet() {
    QFile docs(QStringLiteral(SEAMLESS_RUNTIME_DOC));
    if (!docs.open(QIODevice::ReadOnly)) return {};
    const QByteArray text = docs.readAll(), open = "```qml\n";
    const qsizetype marker = text.indexOf("QtItem.DocsSnippetPlays");
    const qsizetype start = marker < 0 ? -1 : text.indexOf(open, marker);
    const qsizetype end = start < 0 ? -1 : text.indexOf("\n```", start);
    return end < 0 ? QByteArray() : text.mid(start + open.size(), end + 1 - start - open.size());
}

// The share of `image`'s pixels that differ from its top-left one: 0 for a blank frame.
double drawn_share(const QImage& image) {
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    const QRgb corner = rgb.pixel(0, 0);
    qint64 differ = 0;
    for (int y = 0; y < rgb.height(); ++y)
        for (int x = 0; x < rgb.width(); ++x) differ += rgb.pixel(x, y) != corner;
    return double(differ) / (double(rgb.width()) * rgb.height());
}

// While alive: collects the QML warnings and errors from files whose URL contains `file`, for a test to
// check; every message still goes to Qt's handler too.
class QmlMessages {
public:
    explicit QmlMessages(const QString& file) {
        file_ = file;
        messages_.clear();
        previous_ = qInstallMessageHandler(collect);
    }
    ~QmlMessages() { qInstallMessageHandler(previous_); }
    const std::vector<std::string>& messages() const { return messages_; }

private:
    static void collect(QtMsgType type, const QMessageLogContext& context, const QString& message) {
        if (type != QtDebugMsg && type != QtInfoMsg && context.file && QString::fromUtf8(context.file).contains(file_))
            messages_.push_back(message.toStdString());
        if (previous_) previous_(type, context, message);
    }
    static inline QString file_;
    static inline std::vector<std::string> messages_;
    static inline QtMessageHandler previous_ = nullptr;
};

}  // namespace

TEST(QtItem, FramesMatchSeamlessPlay) {
    auto view = view_of(work("cross.seam"));
    QQuickItem* item = item_of(*view);
    ASSERT_NE(item, nullptr);
    ASSERT_EQ(item->property("errorString").toString(), QString());
    for (const char* p : {"0", "0.5", "1"}) {
        item->setProperty("progress", QString(p).toDouble());
        const QImage frame = view->grabWindow();
        const QImage expected(work((std::string("play_t") + p + ".png").c_str()));
        ASSERT_FALSE(expected.isNull()) << p;
        frame.save(work((std::string("qt_t") + p + ".png").c_str()));
        const double db = psnr(frame, expected);
        std::printf("qt test: progress %s: PSNR %.2f dB against seamless-play\n", p, db);
        EXPECT_GE(db, 30.0) << "progress " << p << ": PSNR " << db << " dB against seamless-play (qt_t" << p << ".png)";
    }
}

TEST(QtItem, BadFilesGiveTheRuntimesMessage) {
    const struct {
        const char* file;
        const char* message;
    } cases[] = {{"missing.seam", "cannot open"},
                 {"truncated.seam", "truncated: header: file_size is"},
                 {"newer_major.seam", "unsupported version: header: format version 2."},
                 {"wrong_size.seam", "IMAG section: the image is 256x256 but META says 255x256"}};
    for (const auto& c : cases) {
        auto view = view_of(work(c.file));
        QQuickItem* item = item_of(*view);
        ASSERT_NE(item, nullptr);
        // A file that loads but whose renderer cannot be made is reported from the render thread, at the
        // frame after the one that tried: frames are asked for until then.
        EXPECT_TRUE(wait_until([&] {
            item->update();
            return item->property("status").toInt() == 2;  // SeamlessTransition.Error
        }, 5000)) << c.file;
        const QString error = item->property("errorString").toString();
        EXPECT_TRUE(error.contains(c.file)) << error.toStdString();
        EXPECT_TRUE(error.contains(c.message)) << error.toStdString();
        view->grabWindow();  // draws the item without an asset: nothing, no crash
    }
}

TEST(QtItem, DemoClickPlaysToTheEnd) {
    QQmlApplicationEngine engine;
    engine.addImportPath(QStringLiteral(SEAMLESS_QML_IMPORT_DIR));
    engine.rootContext()->setContextProperty(QStringLiteral("seamFiles"),
                                             QStringList{QUrl::fromLocalFile(work("cross.seam")).toString()});
    engine.load(QUrl::fromLocalFile(QStringLiteral(SEAMLESS_QT_DEMO_QML)));
    ASSERT_FALSE(engine.rootObjects().isEmpty());
    auto* window = qobject_cast<QQuickWindow*>(engine.rootObjects().first());
    ASSERT_NE(window, nullptr);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window));
    QQuickItem* icon = nullptr;
    ASSERT_TRUE(wait_until([&] { return (icon = find_item(window->contentItem(), QStringLiteral("icon0"))) != nullptr; }, 5000));
    ASSERT_EQ(icon->property("progress").toDouble(), 0.0);
    const QPointF centre = icon->mapToScene(QPointF(icon->width() / 2, icon->height() / 2));
    QSignalSpy finished(icon, SIGNAL(finished()));
    QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier, centre.toPoint());
    EXPECT_TRUE(wait_until([&] { return icon->property("running").toBool() || finished.count() > 0; }, 2000));
    EXPECT_TRUE(wait_until([&] { return finished.count() == 1; }, 10000));
    EXPECT_EQ(icon->property("progress").toDouble(), 1.0);
    EXPECT_FALSE(icon->property("running").toBool());
}

// docs/runtime.md's QML snippet, as written there, in a file beside the cup.seam it names: it loads without
// a QML error, shows the image at progress 0, and its tap plays the transition to the mesh (finished(),
// progress 1, a different frame), with no QML warning on the way.
TEST(QtItem, DocsSnippetPlays) {
    const QByteArray snippet = docs_snippet();
    ASSERT_FALSE(snippet.isEmpty()) << "no ```qml block after the QtItem.DocsSnippetPlays marker in " SEAMLESS_RUNTIME_DOC;
    const QString dir = work("snippet");
    ASSERT_TRUE(QDir().mkpath(dir));
    QFile::remove(dir + "/cup.seam");
    ASSERT_TRUE(QFile::copy(work("cross.seam"), dir + "/cup.seam"));
    QFile file(dir + "/Snippet.qml");
    ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(snippet);
    file.close();
    QmlMessages qml(QStringLiteral("Snippet.qml"));
    {
        QQuickView view;
        view.engine()->addImportPath(QStringLiteral(SEAMLESS_QML_IMPORT_DIR));
        view.setSource(QUrl::fromLocalFile(file.fileName()));
        ASSERT_EQ(view.status(), QQuickView::Ready) << (view.errors().isEmpty() ? "" : view.errors().first().toString().toStdString());
        QQuickItem* item = view.rootObject();
        ASSERT_NE(item, nullptr);
        view.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
        ASSERT_TRUE(wait_until([&] { return item->property("status").toInt() != 0; }, 5000));
        ASSERT_EQ(item->property("status").toInt(), 1) << item->property("errorString").toString().toStdString();  // Ready
        const QImage image = view.grabWindow();
        image.save(work("snippet_t0.png"));
        EXPECT_GT(drawn_share(image), 0.05) << "progress 0 shows nothing (snippet_t0.png)";
        QSignalSpy finished(item, SIGNAL(finished()));
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, QPoint(int(item->width() / 2), int(item->height() / 2)));
        EXPECT_TRUE(wait_until([&] { return finished.count() == 1; }, 10000)) << "the tap did not play it to its end";
        EXPECT_EQ(item->property("progress").toDouble(), 1.0);
        const QImage mesh = view.grabWindow();
        mesh.save(work("snippet_t1.png"));
        EXPECT_GT(drawn_share(mesh), 0.05) << "progress 1 shows nothing (snippet_t1.png)";
        EXPECT_LT(psnr(image, mesh), 30.0) << "the frame did not change (snippet_t0.png, snippet_t1.png)";
    }
    for (const std::string& m : qml.messages()) ADD_FAILURE() << "QML: " << m;
}

int main(int argc, char** argv) {
    seamless_use_gles_scene_graph();  // as an application does (qt/seamless_graphics.h)
    QGuiApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
