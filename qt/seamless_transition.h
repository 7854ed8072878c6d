// seamless_transition.h: the QML type SeamlessTransition (import Seamless): a .seam transition as an
// ordinary Qt Quick item. It draws through seamless::runtime_gles inside the scene graph (a QSGRenderNode on
// the OpenGL backend of Qt's RHI, which the application selects: see docs/runtime.md, "In Qt Quick"), framed
// as seamless-play frames it (platform's preview_camera), so progress 0 shows the embedded image exactly.
#pragma once

#include "seamless/seamless.h"  // seam_asset, seam_easing

#include <QQuickItem>
#include <QString>
#include <QUrl>
#include <QVariantAnimation>
#include <QtQml/qqmlregistration.h>

#include <memory>

class SeamlessTransition : public QQuickItem {
    Q_OBJECT
    QML_ELEMENT
    // The .seam file: a local file, qrc: or file: URL (relative URLs resolve against the QML file).
    Q_PROPERTY(QUrl source READ source WRITE setSource NOTIFY sourceChanged)
    // [0, 1]: 0 the flat image, 1 the mesh. Animatable (NumberAnimation on progress, Behavior).
    Q_PROPERTY(qreal progress READ progress WRITE setProgress NOTIFY progressChanged)
    // "linear" (default), "smoothstep", "ease", "ease-in", "ease-out", "ease-in-out".
    Q_PROPERTY(QString easing READ easing WRITE setEasing NOTIFY easingChanged)
    // [0, 0.95]: the share of the duration over which vertex starts are spread (keys by height).
    Q_PROPERTY(qreal stagger READ stagger WRITE setStagger NOTIFY staggerChanged)
    // Progress 0 is the embedded image itself, fading into the mesh (SEAM_RENDER_CROSSFADE).
    Q_PROPERTY(bool crossfade READ crossfade WRITE setCrossfade NOTIFY crossfadeChanged)
    // Camera tilt in radians reached at progress 1 (0.6, as seamless-play).
    Q_PROPERTY(qreal tilt READ tilt WRITE setTilt NOTIFY tiltChanged)
    // Seconds from one end to the other when driven by running / play() / reverse().
    Q_PROPERTY(qreal duration READ duration WRITE setDuration NOTIFY durationChanged)
    // true: plays towards the mesh (direction 1) or the image (-1); false when it arrives (finished()).
    Q_PROPERTY(bool running READ running WRITE setRunning NOTIFY runningChanged)
    Q_PROPERTY(int direction READ direction WRITE setDirection NOTIFY directionChanged)
    Q_PROPERTY(Status status READ status NOTIFY statusChanged)
    // The runtime's message naming the file when status is Error, else empty.
    Q_PROPERTY(QString errorString READ errorString NOTIFY statusChanged)
    Q_PROPERTY(int vertexCount READ vertexCount NOTIFY statusChanged)

public:
    enum Status { Null, Ready, Error };
    Q_ENUM(Status)

    explicit SeamlessTransition(QQuickItem* parent = nullptr);
    ~SeamlessTransition() override;

    QUrl source() const { return source_; }
    void setSource(const QUrl& source);
    qreal progress() const { return progress_; }
    void setProgress(qreal progress);
    QString easing() const { return easing_; }
    void setEasing(const QString& easing);
    qreal stagger() const { return stagger_; }
    void setStagger(qreal stagger);
    bool crossfade() const { return crossfade_; }
    void setCrossfade(bool crossfade);
    qreal tilt() const { return tilt_; }
    void setTilt(qreal tilt);
    qreal duration() const { return duration_; }
    void setDuration(qreal seconds);
    bool running() const { return animation_.state() == QAbstractAnimation::Running; }
    void setRunning(bool running);
    int direction() const { return direction_; }
    void setDirection(int direction);
    Status status() const { return status_; }
    QString errorString() const { return error_; }
    int vertexCount() const { return vertex_count_; }

    // Plays towards the mesh, or back towards the image: from where it is.
    Q_INVOKABLE void play();
    Q_INVOKABLE void reverse();

signals:
    void sourceChanged();
    void progressChanged();
    void easingChanged();
    void staggerChanged();
    void crossfadeChanged();
    void tiltChanged();
    void durationChanged();
    void runningChanged();
    void directionChanged();
    void statusChanged();
    // Emitted when running arrives at its end (progress 1 forwards, 0 in reverse).
    void finished();

protected:
    QSGNode* updatePaintNode(QSGNode* old, UpdatePaintNodeData*) override;
    void releaseResources() override;

private:
    void load();
    void fail(const QString& message);
    void start();

    QUrl source_;
    qreal progress_ = 0, stagger_ = 0, tilt_ = 0.6, duration_ = 0.6;
    QString easing_ = QStringLiteral("linear");
    seam_easing easing_value_{};          // easing_ parsed (all zero: linear)
    bool crossfade_ = false;
    int direction_ = 1;
    Status status_ = Null;
    QString error_;
    int vertex_count_ = 0;
    std::shared_ptr<seam_asset> asset_;  // shared with the render node until it has made its renderer
    bool asset_changed_ = false;          // a new asset (or none) for the node at the next sync
    QVariantAnimation animation_;
};
