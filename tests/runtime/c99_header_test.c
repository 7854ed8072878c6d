/* The C API headers compile as strict C99 (-std=c99 -pedantic-errors) and link against the library. */
#include "seamless/seam_format.h"
#include "seamless/seamless.h"

#include <stdio.h>

int main(void) {
    seam_player player;
    seam_easing ease = seam_easing_from_preset(SEAM_EASE_OUT);
    seam_frame frame;
    seam_player_init(&player, 1.0f, &ease);
    seam_player_play(&player, SEAM_FORWARD);
    while (seam_player_advance(&player, 0.25f)) {
    }
    frame = seam_player_frame(&player);
    if (seam_frame_vertex_t(&frame, 0.0f) != 1.0f) return 1;
    if (seam_view_problem(seam_legacy_views[1], NULL, NULL) != 0 || seam_nearest_axis(seam_legacy_views[0][2]) != 0)
        return 1;
    /* A caller's bugs are results in C too: an unknown preset is linear, a NULL pointer an invalid argument. */
    if (seam_easing_from_preset((seam_easing_preset)17).kind != SEAM_EASING_LINEAR) return 1;
    if (seam_asset_load_memory(NULL, 0, NULL, NULL, NULL) != SEAM_ERROR_INVALID_ARGUMENT) return 1;
    printf("%s\n", seam_result_string(SEAM_ERROR_TRUNCATED));
    return 0;
}
