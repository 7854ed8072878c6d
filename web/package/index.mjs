// seamless-transition: a .seam transition in a WebGL 2 (or 1) canvas (index.d.ts documents the API).
// The WebAssembly module (seamless_wasm.*, built by scripts/build-web) is the C runtime itself, without an
// image decoder; this file moves bytes into it, decodes the file's embedded image with the browser's own
// decoder for it, drives its player from requestAnimationFrame and turns its errors into rejected promises
// and thrown Errors with the runtime's message.
import createSeamlessWasm from './seamless_wasm.mjs';

let wasmPromise = null;
function wasm() {
  if (!wasmPromise) wasmPromise = createSeamlessWasm();
  return wasmPromise;
}

// seam_easing_kind and the CSS presets (seamless.h): a subset of platform's easing_name.h, kept here because
// parsing names in the module would bring sscanf and std::string into it (9 KB of gzipped WebAssembly).
const EASING_KINDS = { linear: 0, smoothstep: 1, cubicBezier: 2, spring: 3 };
const EASING_PRESETS = {
  linear: [0, 0, 0, 0, 0],
  smoothstep: [1, 0, 0, 0, 0],
  ease: [2, 0.25, 0.1, 0.25, 1],
  'ease-in': [2, 0.42, 0, 1, 1],
  'ease-out': [2, 0, 0, 0.58, 1],
  'ease-in-out': [2, 0.42, 0, 0.58, 1],
};
// SEAM_RENDER_* (seamless.h) and seam_stagger_source.
const RENDER_TINT_FROM_IMAGE = 1 << 4, RENDER_ALPHA_BLEND = 1 << 5, RENDER_CROSSFADE = 1 << 6;
const RENDER_SMOOTH_NORMALS = 1 << 0, RENDER_NO_TEXTURE = 1 << 1;
const STAGGER_SOURCES = { none: 0, height: 1, distance: 2, file: 3 };

let canvasIds = 0;

async function bytesOf(source) {
  if (source instanceof ArrayBuffer) return new Uint8Array(source);
  if (ArrayBuffer.isView(source)) return new Uint8Array(source.buffer, source.byteOffset, source.byteLength);
  const response = await fetch(source);
  if (!response.ok) throw new Error(`seamless: cannot fetch ${source}: HTTP ${response.status}`);
  return new Uint8Array(await response.arrayBuffer());
}

// The embedded image's pixels as seam_image_pixels wants them: RGBA8, straight alpha, rows top first, decoded
// as the bytes are (no colour-space conversion, as stb_image in the native runtime). Opaque pixels are
// exact; a 2D canvas keeps premultiplied pixels, so where alpha is below 255 the colour is within one level
// of the file's once blended by that alpha (docs/runtime.md, "On the web"). Not a scratch WebGL context:
// it would count against the browser's limit of live contexts. check(width, height) throws for a size the
// renderer refuses, before any copy of the pixels is made.
async function decodeImage(bytes, check) {
  let bitmap;
  try {
    bitmap = await createImageBitmap(new Blob([bytes]), { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
  } catch (e) {
    // The message the runtime gives for SEAM_ERROR_IMAGE (seam_result_string), with the browser's reason.
    throw new Error(`seamless: image decode failed: IMAG section: the browser cannot decode the embedded image (${e.message})`);
  }
  const { width, height } = bitmap;
  try {
    check(width, height);
    const canvas = globalThis.OffscreenCanvas ? new OffscreenCanvas(width, height)
      : Object.assign(document.createElement('canvas'), { width, height });
    const context = canvas.getContext('2d', { willReadFrequently: true });
    context.drawImage(bitmap, 0, 0);
    return context.getImageData(0, 0, width, height);
  } finally {
    bitmap.close();
  }
}

// Copies `bytes` into the module's memory; the caller frees the pointer.
function copyIn(module, bytes) {
  const p = module._malloc(Math.max(1, bytes.length));
  module.HEAPU8.set(bytes, p);
  return p;
}

function easingArgs(easing) {
  if (typeof easing === 'string') {
    const preset = EASING_PRESETS[easing];
    if (!preset) throw new Error(`seamless: unknown easing "${easing}" (${Object.keys(EASING_PRESETS).join(', ')})`);
    return preset;
  }
  if (easing && typeof easing === 'object' && easing.kind in EASING_KINDS) {
    const p = easing.params || [];
    return [EASING_KINDS[easing.kind], p[0] ?? 0, p[1] ?? 0, p[2] ?? 0, p[3] ?? 0];
  }
  throw new Error('seamless: easing is a preset name or {kind, params}');
}

export class Transition {
  /** Use load(); the constructor is internal. */
  constructor(module, handle, canvas, options) {
    this._m = module;
    this._h = handle;
    this.canvas = canvas;
    this._raf = 0;
    this._last = 0;
    this._done = null;
    this._easing = 'linear';
    this.duration = options.duration ?? 0.6;
    const info = new Uint32Array(4);
    const p = module._malloc(16);
    module._sw_info(handle, p);
    info.set(module.HEAPU32.subarray(p >> 2, (p >> 2) + 4));
    module._free(p);
    const path = module._malloc(4);
    const webglVersion = module._sw_webgl_version(handle, path);
    const rendererGles = module.HEAP32[path >> 2];
    module._free(path);
    this.info = { vertexCount: info[0], triangleCount: info[1], imageWidth: info[2], imageHeight: info[3],
      webglVersion, rendererGles };
    const bg = options.background ?? [255, 255, 255, 255];
    module._sw_set_background(handle, bg[0], bg[1], bg[2], bg[3] ?? 255, options.contrastBackground === false ? 0 : 1);
    if (options.easing) this.easing = options.easing;
    this.draw();
  }

  _alive() {
    if (!this._h) throw new Error('seamless: the transition was disposed');
  }

  /** Progress in [0, 1]: 0 is the flat image, 1 the mesh. Setting it seeks and draws. */
  get progress() {
    this._alive();
    return this._m._sw_progress(this._h);
  }
  set progress(value) {
    this.seek(value);
  }

  get easing() {
    return this._easing;
  }
  set easing(easing) {
    this._alive();
    const [kind, a, b, c, d] = easingArgs(easing);
    this._m._sw_set_easing(this._h, kind, a, b, c, d);
    this._easing = easing;
    this.draw();
  }

  /** True while playing. */
  get playing() {
    return this._h !== 0 && this._m._sw_direction(this._h) !== 0;
  }

  /** Jumps to `progress` and draws; a running play() keeps going from there. */
  seek(progress) {
    this._alive();
    this._m._sw_seek(this._h, Number(progress));
    this.draw();
  }

  /** Plays towards the mesh (direction 1) or the image (-1) from where it is; resolves when it arrives,
   *  or when stopped by another play(), reverse() or dispose(). */
  play(direction = 1) {
    this._alive();
    this._m._sw_play(this._h, direction < 0 ? -1 : 1, this.duration);
    this._finish();
    this._last = 0;
    if (!this._raf) this._raf = requestAnimationFrame((t) => this._tick(t));
    return new Promise((resolve) => (this._done = resolve));
  }

  /** Plays back the way it came (towards the image when it was going to the mesh, and the other way). */
  reverse() {
    this._alive();
    const towards = this._m._sw_direction(this._h);
    const forward = towards === 0 ? this.progress < 0.5 : towards < 0;
    return this.play(forward ? 1 : -1);
  }

  /** Stops where it is. */
  pause() {
    this._alive();
    this._m._sw_play(this._h, 0, this.duration);
    this._stopLoop();
    this._finish();
  }

  /** Sets the drawing buffer's size in pixels (default: the canvas' CSS size times devicePixelRatio). */
  resize(width, height) {
    this._alive();
    const ratio = globalThis.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(width ?? this.canvas.clientWidth * ratio));
    const h = Math.max(1, Math.round(height ?? this.canvas.clientHeight * ratio));
    this.canvas.width = w;
    this.canvas.height = h;
    this._m._sw_resize(this._h, w, h);
    this.draw();
  }

  /** Draws the current frame (done by every call above; for a host that cleared the canvas itself). */
  draw() {
    this._alive();
    if (!this._m._sw_draw(this._h)) throw new Error('seamless: ' + this._m.UTF8ToString(this._m._sw_last_error()));
  }

  /** Frees the WebGL context and the runtime's memory; the object is unusable afterwards. */
  dispose() {
    if (!this._h) return;
    this._stopLoop();
    this._m._sw_destroy(this._h);
    this._h = 0;
    this._finish();
  }

  _tick(now) {
    this._raf = 0;
    if (!this._h) return;
    const dt = this._last ? (now - this._last) / 1000 : 0;
    this._last = now;
    const moving = this._m._sw_advance(this._h, dt);
    this.draw();
    if (moving) this._raf = requestAnimationFrame((t) => this._tick(t));
    else this._finish();
  }

  _stopLoop() {
    if (this._raf) cancelAnimationFrame(this._raf);
    this._raf = 0;
  }

  _finish() {
    const done = this._done;
    this._done = null;
    if (done) done(this._h ? this.progress : null);
  }
}

/** Loads a .seam (an ArrayBuffer, a typed array, or a URL to fetch) into a WebGL 2 context on `canvas`
 *  (WebGL 1 where there is no WebGL 2, or with options.webglVersion 1).
 *  Rejects with the runtime's message when the file does not load (truncated, damaged, a newer major
 *  version) or the canvas has no WebGL 2. */
export async function load(canvas, source, options = {}) {
  const [module, bytes] = await Promise.all([wasm(), bytesOf(source)]);
  const fail = () => new Error('seamless: ' + module.UTF8ToString(module._sw_last_error()));
  const data = copyIn(module, bytes);
  const asset = module._sw_load(data, bytes.length);
  module._free(data);
  if (!asset) throw fail();
  let flags = RENDER_TINT_FROM_IMAGE | RENDER_ALPHA_BLEND;
  if (options.crossfade) flags |= RENDER_CROSSFADE;
  if (options.smoothNormals) flags |= RENDER_SMOOTH_NORMALS;
  if (options.texture === false) flags |= RENDER_NO_TEXTURE;
  const stagger = options.stagger ?? 0;
  const source_ = STAGGER_SOURCES[options.staggerSource ?? (stagger > 0 ? 'height' : 'none')];
  let image = null;
  try {
    if (source_ === undefined) throw new Error(`seamless: unknown staggerSource "${options.staggerSource}"`);
    const sizePtr = module._malloc(4);
    const imagePtr = module._seam_asset_image(asset, sizePtr);
    const imageSize = module.HEAPU32[sizePtr >> 2];
    module._free(sizePtr);
    // A copy: the module's memory may grow (and its views detach) while the browser decodes.
    const fits = (width, height) => {
      if (!module._sw_image_fits(asset, width, height)) throw fail();
    };
    if (imagePtr && !(flags & RENDER_NO_TEXTURE)) image = await decodeImage(module.HEAPU8.slice(imagePtr, imagePtr + imageSize), fits);
  } catch (e) {
    module._seam_asset_free(asset);
    throw e;
  }
  if (!canvas.id) canvas.id = `seamless-canvas-${++canvasIds}`;
  const selector = '#' + canvas.id;
  const selectorBytes = module.lengthBytesUTF8(selector) + 1;
  const selectorPtr = module._malloc(selectorBytes);
  module.stringToUTF8(selector, selectorPtr, selectorBytes);
  const pixels = image ? copyIn(module, image.data) : 0;
  // sw_create owns the asset from here, also when it fails.
  const handle = module._sw_create(selectorPtr, asset, pixels, image ? image.width : 0, image ? image.height : 0, flags,
    options.crossfadeSpan ?? 0, source_, stagger, options.tilt ?? 0.6, options.preserveDrawingBuffer ? 1 : 0,
    options.webglVersion === 1 ? 1 : 2);
  if (pixels) module._free(pixels);
  module._free(selectorPtr);
  if (!handle) throw fail();
  return new Transition(module, handle, canvas, options);
}
