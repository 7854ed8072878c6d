// player.cpp: the per-widget player of seamless.h. O(1) per call, no allocation, no global state.
#include "seamless/seamless.h"
#include "frame_rules.h"

#include <cmath>

using seam_runtime::clamp_stagger;
using seam_runtime::clamp_unit;

extern "C" {

void seam_player_init(seam_player* player, float duration_seconds, const seam_easing* easing) {
    if (!player) return;
    player->easing = easing ? *easing : seam_easing_linear();
    player->duration = duration_seconds;
    player->progress = 0.0f;
    player->stagger = 0.0f;
    player->direction = SEAM_PAUSED;
}

void seam_player_set_stagger(seam_player* player, float stagger) {
    if (!player) return;
    player->stagger = clamp_stagger(stagger);
}

void seam_player_play(seam_player* player, int32_t direction) {
    if (!player) return;
    // progress is untouched: a reversal continues from here. Any other value pauses.
    player->direction = direction == SEAM_FORWARD || direction == SEAM_REVERSE ? direction : SEAM_PAUSED;
}

void seam_player_seek(seam_player* player, float progress) {
    if (!player) return;
    player->progress = clamp_unit(progress);
}

int seam_player_advance(seam_player* player, float dt) {
    if (!player || (player->direction != SEAM_FORWARD && player->direction != SEAM_REVERSE)) return 0;
    if (!(dt > 0.0f)) dt = 0.0f;  // also catches NaN
    // A duration that is not > 0 (NaN included) takes no time: the player arrives on this step. An infinite
    // dt over an infinite duration is no step.
    float step = player->duration > 0.0f ? dt / player->duration : INFINITY;
    if (!(step >= 0.0f)) step = 0.0f;
    player->progress = clamp_unit(player->progress);  // a struct filled by hand
    // Within kSnap of an end counts as the end, so that float rounding never adds an invisible extra frame.
    const float kSnap = 1e-6f;
    if (player->direction == SEAM_FORWARD) {
        player->progress = player->progress + step >= 1.0f - kSnap ? 1.0f : player->progress + step;
        if (player->progress >= 1.0f) {
            player->direction = SEAM_PAUSED;
            return 0;
        }
    } else {
        player->progress = player->progress - step <= kSnap ? 0.0f : player->progress - step;
        if (player->progress <= 0.0f) {
            player->direction = SEAM_PAUSED;
            return 0;
        }
    }
    return 1;
}

float seam_player_value(const seam_player* player) {
    if (!player) return 0.0f;
    return seam_ease(&player->easing, player->progress);
}

seam_frame seam_player_frame(const seam_player* player) {
    seam_frame frame = {0.0f, 0.0f, {SEAM_EASING_LINEAR, {0, 0, 0, 0}}};
    if (!player) return frame;
    frame.progress = player->progress;
    frame.stagger = player->stagger;
    frame.easing = player->easing;
    return frame;
}

}  // extern "C"
