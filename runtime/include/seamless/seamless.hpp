// seamless.hpp: a thin C++ convenience over seamless.h: owning handles (move-only, RAII) for the asset
// and the renderer, and a Player class over seam_player. No exceptions, no STL; every failing call still
// returns its seam_result.
#ifndef SEAMLESS_HPP
#define SEAMLESS_HPP

#include "seamless/seamless.h"

namespace seamless {

class Asset {
public:
    Asset() = default;
    explicit Asset(seam_asset* adopted) : asset_(adopted) {}
    Asset(const Asset&) = delete;
    Asset& operator=(const Asset&) = delete;
    Asset(Asset&& other) noexcept : asset_(other.asset_) { other.asset_ = nullptr; }
    Asset& operator=(Asset&& other) noexcept {
        if (this != &other) {
            seam_asset_free(asset_);
            asset_ = other.asset_;
            other.asset_ = nullptr;
        }
        return *this;
    }
    ~Asset() { seam_asset_free(asset_); }

    seam_result load_file(const char* path, seam_diagnostic* diagnostic = nullptr,
                          const seam_load_options* options = nullptr) {
        *this = Asset();
        return seam_asset_load_file(path, options, &asset_, diagnostic);
    }
    seam_result load_memory(const void* data, size_t size, seam_diagnostic* diagnostic = nullptr,
                            const seam_load_options* options = nullptr) {
        *this = Asset();
        return seam_asset_load_memory(data, size, options, &asset_, diagnostic);
    }
    seam_info info() const {
        seam_info i;
        seam_asset_get_info(asset_, &i);
        return i;
    }
    const seam_asset* get() const { return asset_; }
    explicit operator bool() const { return asset_ != nullptr; }

private:
    seam_asset* asset_ = nullptr;
};

class Player {
public:
    explicit Player(float duration_seconds, const seam_easing& easing = seam_easing_linear()) {
        seam_player_init(&player_, duration_seconds, &easing);
    }
    void play(int32_t direction = SEAM_FORWARD) { seam_player_play(&player_, direction); }
    void reverse() { seam_player_play(&player_, player_.direction == SEAM_REVERSE ? SEAM_FORWARD : SEAM_REVERSE); }
    void seek(float progress) { seam_player_seek(&player_, progress); }
    void set_stagger(float stagger) { seam_player_set_stagger(&player_, stagger); }
    bool advance(float dt) { return seam_player_advance(&player_, dt) != 0; }
    float value() const { return seam_player_value(&player_); }
    float progress() const { return player_.progress; }
    seam_frame frame() const { return seam_player_frame(&player_); }
    const seam_player& raw() const { return player_; }

private:
    seam_player player_;
};

// Needs seamless_runtime_gles and a current GL context for its whole life.
class Renderer {
public:
    Renderer() = default;
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;
    Renderer(Renderer&& other) noexcept : renderer_(other.renderer_) { other.renderer_ = nullptr; }
    Renderer& operator=(Renderer&& other) noexcept {
        if (this != &other) {
            seam_renderer_destroy(renderer_);
            renderer_ = other.renderer_;
            other.renderer_ = nullptr;
        }
        return *this;
    }
    ~Renderer() { seam_renderer_destroy(renderer_); }

    seam_result create(const Asset& asset, const seam_renderer_options* options = nullptr,
                       seam_diagnostic* diagnostic = nullptr) {
        *this = Renderer();
        return seam_renderer_create(asset.get(), options, &renderer_, diagnostic);
    }
    seam_result draw(const seam_frame& frame, const seam_camera& camera) {
        return seam_renderer_draw(renderer_, &frame, &camera);
    }
    seam_renderer* get() const { return renderer_; }
    explicit operator bool() const { return renderer_ != nullptr; }

private:
    seam_renderer* renderer_ = nullptr;
};

}  // namespace seamless

#endif
