// seamless_transition.cpp: SeamlessTransition (seamless_transition.h) and its render node.
#include "seamless_transition.h"

#include "seamless/seam_format.h"  // SEAM_MAX_FILE_SIZE
#include "seamless/seamless.h"
#include "seamless_platform/easing_name.h"
#include "seamless_platform/preview.h"

#include <QFile>
#include <QMutex>
#include <QQmlContext>
#include <QQmlFile>
#include <QQuickWindow>
#include <QSGRenderNode>

#include <GLES2/gl2.h>

#include <algorithm>
#include <cmath>

namespace {

// What the item hands the node at each sync (the GUI thread is blocked meanwhile).
struct NodeState {
    std::shared_ptr<seam_asset> asset;  // set when the node must (re)make its renderer
    bool new_asset = false;
    seam_frame frame{};
    uint32_t flags = 0;
    float tilt = 0.6f;
    QSizeF item_size;
    QRectF scene_rect;     // the item in the window, device pixels
    int window_height = 0; // device pixels
};

// Draws the transition into the item's rectangle of whatever target the scene graph renders to. Lives on
// the render thread; its GL objects are made and freed there, with the scene graph's context current.
class TransitionNode : public QSGRenderNode {
public:
    ~TransitionNode() override { releaseResources(); }

    void sync(const NodeState& s) {
        if (s.new_asset) {
            pending_ = s.asset;
            remake_ = true;
            flags_ = s.flags;
        } else if (s.flags != flags_) {
            flags_ = s.flags;
            remake_ = true;  // the flags are the renderer's creation options
        }
        frame_ = s.frame;
        tilt_ = s.tilt;
        size_ = s.item_size;
        scene_rect_ = s.scene_rect;
        window_height_ = s.window_height;
    }

    // The renderer's message when it could not be made (read by the item at its next sync), else empty.
    QString takeError() {
        QMutexLocker lock(&mutex_);
        QString e = error_;
        error_.clear();
        return e;
    }

    StateFlags changedStates() const override {
        return DepthState | StencilState | ScissorState | ColorState | BlendState | CullState | ViewportState;
    }
    RenderingFlags flags() const override { return BoundedRectRendering; }
    QRectF rect() const override { return QRectF(QPointF(0, 0), size_); }

    void releaseResources() override {
        seam_renderer_destroy(renderer_);
        renderer_ = nullptr;
    }

    void render(const RenderState*) override {
        if (remake_) make_renderer();
        if (!renderer_ || size_.isEmpty()) return;
        // The item's rectangle in the window's pixels, GL's origin at the bottom left.
        const GLint x = GLint(std::lround(scene_rect_.left())), w = GLint(std::lround(scene_rect_.right())) - x;
        const GLint top = GLint(std::lround(scene_rect_.top())), h = GLint(std::lround(scene_rect_.bottom())) - top;
        const GLint y = GLint(window_height_) - top - h;
        if (w <= 0 || h <= 0) return;
        glViewport(x, y, w, h);
        glEnable(GL_SCISSOR_TEST);
        glScissor(x, y, w, h);
        glDepthMask(GL_TRUE);
        glClearDepthf(1.0f);
        glClear(GL_DEPTH_BUFFER_BIT);  // the item's own depth; the colour under it is the scene's
        seamless::platform::PreviewOptions view;
        view.width = w;
        view.height = h;
        view.tilt = tilt_;
        view.easing = frame_.easing;
        const seam_camera camera = seamless::platform::preview_camera(fit_, box_, view, frame_.progress);
        seam_renderer_draw(renderer_, &frame_, &camera);
        glDisable(GL_SCISSOR_TEST);
    }

private:
    void make_renderer() {
        remake_ = false;
        releaseResources();
        std::shared_ptr<seam_asset> asset = std::move(pending_);
        if (!asset) return;
        seam_info info;
        seam_asset_get_info(asset.get(), &info);
        std::vector<float> keys;
        seam_diagnostic d{};
        if (frame_.stagger > 0) {
            keys.resize(info.vertex_count);
            seam_stagger_desc desc{};
            desc.source = SEAM_STAGGER_HEIGHT;
            if (seam_stagger_keys(asset.get(), &desc, keys.data(), &d) != SEAM_OK) keys.clear();
        }
        seam_renderer_options options{};
        options.flags = flags_;
        options.stagger_keys = keys.empty() ? nullptr : keys.data();
        const seam_result r = seam_renderer_create(asset.get(), &options, &renderer_, &d);
        if (r != SEAM_OK) {
            QMutexLocker lock(&mutex_);
            error_ = QString::fromUtf8(seam_result_string(r)) + QStringLiteral(": ") + QString::fromUtf8(d.message);
            renderer_ = nullptr;
            return;
        }
        seam_image_fit_compute(asset.get(), &fit_, nullptr);
        box_ = seamless::platform::target_box(asset.get());
        pending_ = asset;  // kept for a remake when the flags change
    }

    std::shared_ptr<seam_asset> pending_;
    bool remake_ = false;
    uint32_t flags_ = 0;
    seam_renderer* renderer_ = nullptr;
    seam_image_fit fit_{};
    seamless::platform::TargetBox box_{};
    seam_frame frame_{};
    float tilt_ = 0.6f;
    QSizeF size_;
    QRectF scene_rect_;
    int window_height_ = 0;
    QMutex mutex_;
    QString error_;
};

}  // namespace

SeamlessTransition::SeamlessTransition(QQuickItem* parent) : QQuickItem(parent) {
    setFlag(ItemHasContents, true);
    animation_.setEasingCurve(QEasingCurve::Linear);  // the transition's own easing applies per vertex
    connect(&animation_, &QVariantAnimation::valueChanged, this, [this](const QVariant& v) { setProgress(v.toReal()); });
    connect(&animation_, &QVariantAnimation::finished, this, [this] {
        emit runningChanged();
        emit finished();
    });
}

SeamlessTransition::~SeamlessTransition() = default;

void SeamlessTransition::setSource(const QUrl& source) {
    if (source == source_) return;
    source_ = source;
    emit sourceChanged();
    if (isComponentComplete() || !qmlContext(this)) load();
    else QMetaObject::invokeMethod(this, [this] { load(); }, Qt::QueuedConnection);
}

void SeamlessTransition::fail(const QString& message) {
    asset_.reset();
    asset_changed_ = true;
    vertex_count_ = 0;
    error_ = message;
    status_ = Error;
    qWarning("SeamlessTransition: %s", qPrintable(message));
    emit statusChanged();
    update();
}

void SeamlessTransition::load() {
    if (source_.isEmpty()) {
        asset_.reset();
        asset_changed_ = true;
        error_.clear();
        vertex_count_ = 0;
        status_ = Null;
        emit statusChanged();
        update();
        return;
    }
    const QQmlContext* context = qmlContext(this);
    const QUrl url = context ? context->resolvedUrl(source_) : source_;
    const QString path = QQmlFile::urlToLocalFileOrQrc(url);
    const QString name = path.isEmpty() ? url.toString() : path;
    if (path.isEmpty()) return fail(name + QStringLiteral(": only local files and qrc: resources are read"));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return fail(name + QStringLiteral(": cannot open: ") + file.errorString());
    if (file.size() > qint64(SEAM_MAX_FILE_SIZE))
        return fail(name + QStringLiteral(": %1 bytes, above the runtime's limit").arg(file.size()));
    const QByteArray bytes = file.readAll();
    seam_asset* asset = nullptr;
    seam_diagnostic d{};
    const seam_result r = seam_asset_load_memory(bytes.constData(), size_t(bytes.size()), nullptr, &asset, &d);
    if (r != SEAM_OK)
        return fail(name + QStringLiteral(": ") + QString::fromUtf8(seam_result_string(r)) + QStringLiteral(": ") +
                    QString::fromUtf8(d.message));
    asset_ = std::shared_ptr<seam_asset>(asset, seam_asset_free);
    asset_changed_ = true;
    seam_info info;
    seam_asset_get_info(asset, &info);
    vertex_count_ = int(info.vertex_count);
    error_.clear();
    status_ = Ready;
    emit statusChanged();
    update();
}

void SeamlessTransition::setProgress(qreal progress) {
    progress = std::isfinite(progress) ? std::clamp(progress, qreal(0), qreal(1)) : 0;
    if (progress == progress_) return;
    progress_ = progress;
    emit progressChanged();
    update();
}

void SeamlessTransition::setEasing(const QString& easing) {
    seam_easing parsed;
    if (!seamless::platform::parse_easing_name(easing.toStdString(), &parsed)) {
        qWarning("SeamlessTransition: unknown easing \"%s\" (%s)", qPrintable(easing), SEAMLESS_EASING_NAMES);
        return;
    }
    if (easing == easing_) return;
    easing_ = easing;
    easing_value_ = parsed;
    emit easingChanged();
    update();
}

void SeamlessTransition::setStagger(qreal stagger) {
    stagger = std::isfinite(stagger) ? std::clamp(stagger, qreal(0), qreal(0.95)) : 0;
    if (stagger == stagger_) return;
    const bool keys_change = (stagger > 0) != (stagger_ > 0);
    stagger_ = stagger;
    if (keys_change && asset_) asset_changed_ = true;  // keys are made with the renderer
    emit staggerChanged();
    update();
}

void SeamlessTransition::setCrossfade(bool crossfade) {
    if (crossfade == crossfade_) return;
    crossfade_ = crossfade;
    emit crossfadeChanged();
    update();
}

void SeamlessTransition::setTilt(qreal tilt) {
    if (tilt == tilt_ || !std::isfinite(tilt)) return;
    tilt_ = tilt;
    emit tiltChanged();
    update();
}

void SeamlessTransition::setDuration(qreal seconds) {
    if (seconds == duration_ || !(seconds >= 0)) return;
    duration_ = seconds;
    emit durationChanged();
}

void SeamlessTransition::setDirection(int direction) {
    direction = direction < 0 ? -1 : 1;
    if (direction == direction_) return;
    direction_ = direction;
    emit directionChanged();
    if (running()) start();
}

void SeamlessTransition::start() {
    const qreal end = direction_ > 0 ? 1 : 0;
    animation_.stop();
    animation_.setStartValue(progress_);
    animation_.setEndValue(end);
    animation_.setDuration(int(std::lround(1000 * duration_ * std::fabs(end - progress_))));
    animation_.start();
}

void SeamlessTransition::setRunning(bool running) {
    if (running == this->running()) return;
    if (running) start();
    else animation_.stop();
    emit runningChanged();
}

void SeamlessTransition::play() {
    setDirection(1);
    if (!running()) setRunning(true);
}

void SeamlessTransition::reverse() {
    const bool forward = running() ? direction_ < 0 : progress_ < 0.5;
    setDirection(forward ? 1 : -1);
    if (!running()) setRunning(true);
}

QSGNode* SeamlessTransition::updatePaintNode(QSGNode* old, UpdatePaintNodeData*) {
    auto* node = static_cast<TransitionNode*>(old);
    if (!asset_ && !node) return nullptr;
    if (!node) node = new TransitionNode;
    const QString error = node->takeError();
    if (!error.isEmpty()) QMetaObject::invokeMethod(this, [this, error] { fail(source_.toString() + QStringLiteral(": ") + error); }, Qt::QueuedConnection);
    NodeState s;
    s.new_asset = asset_changed_;
    s.asset = asset_;
    asset_changed_ = false;
    s.frame.progress = float(progress_);
    s.frame.stagger = float(stagger_);
    s.frame.easing = easing_value_;
    s.flags = SEAM_RENDER_TINT_FROM_IMAGE | SEAM_RENDER_ALPHA_BLEND | (crossfade_ ? uint32_t(SEAM_RENDER_CROSSFADE) : 0u);
    s.tilt = float(tilt_);
    s.item_size = size();
    const qreal ratio = window() ? window()->effectiveDevicePixelRatio() : 1;
    const QRectF scene = mapRectToScene(boundingRect());
    s.scene_rect = QRectF(scene.topLeft() * ratio, scene.size() * ratio);
    s.window_height = window() ? int(std::lround(window()->height() * ratio)) : 0;
    node->sync(s);
    node->markDirty(QSGNode::DirtyMaterial);
    return node;
}

void SeamlessTransition::releaseResources() { asset_changed_ = true; }
