/* host_loop.c: how a UI framework drives a seamless player (C99, runtime only). The widget owns its player
 * and its vertex buffer; both are set up once, so the frame loop allocates nothing. A GPU host calls
 * seam_renderer_draw(renderer, &frame, &camera) where this one calls seam_interpolate.
 *   seamless_host_loop FILE.seam */
#include "seamless/seamless.h"

#include <stdio.h>
#include <stdlib.h>

typedef struct widget {
    const seam_asset* asset; /* shared, immutable: many widgets may use one asset */
    seam_player player;      /* per widget, caller-owned */
    float* positions;        /* vertex_count * 3, allocated once */
} widget;

int main(int argc, char** argv) {
    seam_asset* asset = NULL;
    seam_diagnostic d;
    if (argc != 2) { fprintf(stderr, "usage: %s FILE.seam\n", argv[0]); return 2; }
    if (seam_asset_load_file(argv[1], NULL, &asset, &d) != SEAM_OK) { fprintf(stderr, "%s\n", d.message); return 1; }
    seam_info info;
    seam_asset_get_info(asset, &info);

    widget w;
    seam_easing ease = seam_easing_from_preset(SEAM_EASE_IN_OUT);
    w.asset = asset;
    seam_player_init(&w.player, 0.4f /* seconds */, &ease);
    w.positions = (float*)malloc(sizeof(float) * 3 * info.vertex_count);
    if (!w.positions) return 1;

    /* The UI: the pointer enters at frame 0 (unfold to 3D), leaves at frame 15 (fold back mid-way). */
    const float dt = 1.0f / 60.0f;
    int animating = 0;
    for (int frame = 0; frame < 60; ++frame) {
        if (frame == 0) { seam_player_play(&w.player, SEAM_FORWARD); animating = 1; }
        if (frame == 15) { seam_player_play(&w.player, SEAM_REVERSE); animating = 1; } /* no jump */
        if (!animating) continue; /* idle widgets cost nothing */
        animating = seam_player_advance(&w.player, dt);
        seam_frame f = seam_player_frame(&w.player);
        seam_interpolate(w.asset, &f, NULL, w.positions); /* or seam_renderer_draw */
        printf("frame %2d  progress %.3f  t %.3f  last vertex z %.4f%s\n", frame, w.player.progress,
               seam_player_value(&w.player), w.positions[3 * info.vertex_count - 1], animating ? "" : "  (settled)");
    }
    free(w.positions);
    seam_asset_free(asset);
    return 0;
}
