// Types of seamless-transition (index.mjs): a .seam transition in a WebGL 2 canvas.

/** A CSS-like preset, or a seam_easing given by hand (parameters clamped as seamless.h states). */
export type Easing =
  | 'linear' | 'smoothstep' | 'ease' | 'ease-in' | 'ease-out' | 'ease-in-out'
  | { kind: 'linear' | 'smoothstep' | 'cubicBezier' | 'spring'; params?: [number?, number?, number?, number?] };

export interface LoadOptions {
  /** Seconds from one end to the other for play() (default 0.6). */
  duration?: number;
  /** Default 'linear'. */
  easing?: Easing;
  /** [0, 0.95]: share of the duration over which vertex starts are spread (default 0). */
  stagger?: number;
  /** Where stagger keys come from (default 'height' when stagger > 0). */
  staggerSource?: 'none' | 'height' | 'distance' | 'file';
  /** t = 0 is the embedded image itself, fading into the mesh until progress crossfadeSpan (default 0.2). */
  crossfade?: boolean;
  crossfadeSpan?: number;
  /** Camera tilt in radians reached at progress 1 (default 0.6, as seamless-play). */
  tilt?: number;
  /** RGBA 0-255 the canvas is cleared to (default opaque white). */
  background?: [number, number, number, number?];
  /** Replace a background as light as the mesh by a contrasting one, as seamless-play does (default true). */
  contrastBackground?: boolean;
  smoothNormals?: boolean;
  /** false: draw the flat state in the mesh colour, not the embedded image. */
  texture?: boolean;
  /** 1: draw with WebGL 1 (the renderer's GLES 2 path) even where WebGL 2 exists (default 2; WebGL 1 is the
   *  fallback where the browser has no WebGL 2). */
  webglVersion?: 1 | 2;
  /** Keep the drawing buffer after compositing (to read the canvas back, e.g. in tests). */
  preserveDrawingBuffer?: boolean;
}

export interface TransitionInfo {
  vertexCount: number;
  triangleCount: number;
  imageWidth: number;
  imageHeight: number;
  /** The WebGL version of its context. */
  webglVersion: 1 | 2;
  /** The runtime renderer's path: 3 (GLES 3 features: vertex arrays, 32-bit indices) or 2. */
  rendererGles: 2 | 3;
}

export class Transition {
  readonly canvas: HTMLCanvasElement;
  readonly info: TransitionInfo;
  /** Seconds from one end to the other for play(). */
  duration: number;
  /** [0, 1]: 0 the flat image, 1 the mesh. Setting it seeks and draws. */
  progress: number;
  easing: Easing;
  readonly playing: boolean;
  /** Jumps to progress and draws. */
  seek(progress: number): void;
  /** Plays towards the mesh (1) or the image (-1); resolves with the progress where it stopped. */
  play(direction?: 1 | -1): Promise<number | null>;
  /** Plays back the way it came. */
  reverse(): Promise<number | null>;
  pause(): void;
  /** Drawing-buffer size in pixels (default: CSS size × devicePixelRatio). */
  resize(width?: number, height?: number): void;
  draw(): void;
  /** Frees the WebGL context and the runtime's memory. */
  dispose(): void;
}

/** Loads a .seam into a WebGL 2 context on canvas. Rejects with an Error carrying the runtime's message
 *  when the file does not load (missing, truncated, damaged, a newer major version), its embedded image does
 *  not decode in the browser or is not the size the file says, or there is no WebGL 2. */
export function load(canvas: HTMLCanvasElement, source: ArrayBuffer | ArrayBufferView | string | URL,
  options?: LoadOptions): Promise<Transition>;
