// render_three.mjs JOB.json: loads glTF files in three.js (npm three, GLTFLoader) inside Debian's headless
// Chromium (driven by npm playwright-core) and renders them with given cameras, so that the tests can
// compare the frames with seamless-play's. JOB:
//   {"width": W, "height": H, "background": [r, g, b],
//    "cases": [{"file": "/abs/x.glb",
//               "frames": [{"weight": w, "view_projection": [16 floats, column-major], "output": "/abs/f.png"}],
//               "animation_times": [seconds...]}]}
// EXT_meshopt_compression files are decoded by three.js's own MeshoptDecoder (three/addons/libs).
// Each frame sets the morph weight and draws with view_projection as the camera (world = view space).
// Prints one JSON line per case: {file, animation_duration, weights_at_times, extras} (the first
// animation played with an AnimationMixer at each time, and the mesh's extras as three.js reads them).
// Serves the files from 127.0.0.1 only. Exit 0 on success, 1 on any failure (message on stderr).
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium } from './headless_chromium.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const threeDir = path.join(here, 'node_modules', 'three');
const job = JSON.parse(fs.readFileSync(process.argv[2], 'utf8'));
const served = new Set(job.cases.map((c) => path.resolve(c.file)));
for (const c of job.cases) {
  const bin = path.resolve(c.file).replace(/\.gltf$/i, '.bin');
  if (bin !== path.resolve(c.file)) served.add(bin);
}

const page_html = `<!doctype html><html><head><meta charset="utf-8">
<script type="importmap">{"imports": {"three": "/three/build/three.module.js", "three/addons/": "/three/examples/jsm/"}}</script>
</head><body style="margin:0"><canvas id="c"></canvas><script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
window.renderCase = async (job, c) => {
  const canvas = document.getElementById('c');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true, alpha: false });
  renderer.setPixelRatio(1);
  renderer.setSize(job.width, job.height, false);
  renderer.setClearColor(new THREE.Color().setRGB(job.background[0] / 255, job.background[1] / 255, job.background[2] / 255, THREE.SRGBColorSpace), 1);
  const gltf = await new GLTFLoader().setMeshoptDecoder(MeshoptDecoder).loadAsync(c.url);
  let mesh = null;
  gltf.scene.traverse((o) => { if (o.isMesh && !mesh) mesh = o; });
  if (!mesh || !mesh.morphTargetInfluences) throw new Error('no morphed mesh in ' + c.url);
  mesh.frustumCulled = false;
  const frames = [];
  for (const f of c.frames) {
    const camera = new THREE.Camera();
    camera.projectionMatrix.fromArray(f.view_projection);
    camera.projectionMatrixInverse.copy(camera.projectionMatrix).invert();
    mesh.morphTargetInfluences[0] = f.weight;
    renderer.render(gltf.scene, camera);
    frames.push(canvas.toDataURL('image/png'));
  }
  const weights = [];
  let duration = null;
  if (gltf.animations.length > 0) {
    const mixer = new THREE.AnimationMixer(gltf.scene);
    const action = mixer.clipAction(gltf.animations[0]);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    duration = gltf.animations[0].duration;
    for (const t of c.animation_times || []) {
      mixer.setTime(t);
      weights.push(mesh.morphTargetInfluences[0]);
    }
  }
  renderer.dispose();
  return { frames, duration, weights, extras: mesh.userData };
};
window.ready = true;
</script></body></html>`;

const types = { '.js': 'text/javascript', '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json', '.bin': 'application/octet-stream' };
const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://127.0.0.1');
  let file = null;
  if (url.pathname === '/') {
    res.writeHead(200, { 'content-type': 'text/html' });
    res.end(page_html);
    return;
  } else if (url.pathname.startsWith('/three/')) {
    file = path.join(threeDir, path.normalize(decodeURIComponent(url.pathname.slice(7))));
    if (!file.startsWith(threeDir + path.sep)) file = null;
  } else if (url.pathname.startsWith('/file/')) {
    file = path.resolve('/' + decodeURIComponent(url.pathname.slice(6)));
    if (!served.has(file)) file = null;
  }
  if (!file || !fs.existsSync(file)) {
    res.writeHead(404);
    res.end();
    return;
  }
  res.writeHead(200, { 'content-type': types[path.extname(file).toLowerCase()] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});

let browser = null, failed = false;
try {
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const origin = `http://127.0.0.1:${server.address().port}`;
  browser = await launchChromium();
  const page = await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(origin + '/');
  await page.waitForFunction(() => window.ready === true, null, { timeout: 30000 });
  for (const c of job.cases) {
    const url = origin + '/file' + path.resolve(c.file).split(path.sep).map(encodeURIComponent).join('/');
    const result = await page.evaluate(([j, cc]) => window.renderCase(j, cc), [{ width: job.width, height: job.height, background: job.background }, { ...c, url }]);
    result.frames.forEach((dataUrl, k) => {
      fs.writeFileSync(c.frames[k].output, Buffer.from(dataUrl.slice(dataUrl.indexOf(',') + 1), 'base64'));
    });
    console.log(JSON.stringify({ file: c.file, animation_duration: result.duration, weights_at_times: result.weights, extras: result.extras }));
  }
  if (errors.length) throw new Error('page errors: ' + errors.join('; '));
} catch (e) {
  console.error('render_three.mjs: ' + (e && e.stack ? e.stack : e));
  failed = true;
} finally {
  if (browser) await browser.close();
  server.close();
}
process.exit(failed ? 1 : 0);
