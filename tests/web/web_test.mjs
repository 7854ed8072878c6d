// web_test.mjs PACKAGE_DIR DEMO_DIR WORK_DIR: the web package (scripts/build-web) in Debian's headless
// Chromium (tests/gltf/headless_chromium.mjs). WORK_DIR holds tests/support/make_binding_files.sh's files:
// cross.seam, truncated.seam, newer_major.seam, wrong_size.seam and seamless-play's frames play_t0.png, play_t0.5.png,
// play_t1.png (256 x 256, its default camera).
// Checks, each a failure message on stderr and exit 1:
//   - the canvas at progress 0, 0.5 and 1 against seamless-play's frame, on WebGL 2 (the renderer's GLES 3
//     path) and WebGL 1 (its GLES 2 path): PSNR >= 30 dB over the widget;
//   - a truncated file, a newer major version, an embedded image (decoded by the browser) of another size
//     than META's and a missing URL reject load() with the runtime's message (or the HTTP status), and the
//     page raises no error;
//   - the demo page: pressing its button plays the transition to its end (progress 1, the promise resolves).
// With --bench VERTICES_SEAM: prints the mean frame time of that file's transition drawn 200 times instead.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { launchChromium } from '../gltf/headless_chromium.mjs';

const [packageDir, demoDir, workDir] = process.argv.slice(2, 5).map((p) => path.resolve(p));
const benchIndex = process.argv.indexOf('--bench');
const benchFile = benchIndex > 0 ? path.resolve(process.argv[benchIndex + 1]) : null;
const kMinPsnr = 30;

const roots = { '/pkg/': packageDir, '/demo/': demoDir, '/work/': workDir };
if (benchFile) roots['/bench/'] = path.dirname(benchFile);
const types = { '.mjs': 'text/javascript', '.js': 'text/javascript', '.wasm': 'application/wasm', '.html': 'text/html',
  '.png': 'image/png' };
const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://127.0.0.1');
  let file = null;
  if (url.pathname === '/') {
    res.writeHead(200, { 'content-type': 'text/html' });
    res.end('<!doctype html><html><body><canvas id="c" width="256" height="256"></canvas></body></html>');
    return;
  }
  for (const [prefix, root] of Object.entries(roots)) {
    if (!url.pathname.startsWith(prefix)) continue;
    const candidate = path.join(root, path.normalize(decodeURIComponent(url.pathname.slice(prefix.length))));
    if (candidate.startsWith(root + path.sep)) file = candidate;
  }
  // The demo imports ./seamless-transition/: the package, as scripts/web-demo links it.
  if (url.pathname.startsWith('/demo/seamless-transition/'))
    file = path.join(packageDir, path.normalize(decodeURIComponent(url.pathname.slice('/demo/seamless-transition/'.length))));
  if (url.pathname === '/demo/cross.seam') file = path.join(workDir, 'cross.seam');
  if (!file || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    res.writeHead(404);
    res.end();
    return;
  }
  res.writeHead(200, { 'content-type': types[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});

// In the page: PSNR of the WebGL canvas against a PNG, over all RGB of the widget.
async function pagePsnr(pngUrl) {
  const canvas = document.getElementById('c');
  const read = (source, w, h) => {
    const c2 = document.createElement('canvas');
    c2.width = w;
    c2.height = h;
    const g = c2.getContext('2d');
    g.drawImage(source, 0, 0);
    return g.getImageData(0, 0, w, h).data;
  };
  const image = new Image();
  image.src = pngUrl;
  await image.decode();
  if (image.width !== canvas.width || image.height !== canvas.height)
    return { error: `the PNG is ${image.width}x${image.height}, the canvas ${canvas.width}x${canvas.height}` };
  const a = read(canvas, canvas.width, canvas.height), b = read(image, canvas.width, canvas.height);
  let sum = 0, n = 0;
  for (let i = 0; i < a.length; i += 4)
    for (let k = 0; k < 3; ++k) {
      const d = a[i + k] - b[i + k];
      sum += d * d;
      ++n;
    }
  const mse = sum / n;
  return { psnr: mse === 0 ? 99 : 10 * Math.log10((255 * 255) / mse) };
}

const failures = [];
let browser = null;
try {
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const origin = `http://127.0.0.1:${server.address().port}`;
  browser = await launchChromium();
  const page = await browser.context.newPage();
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(origin + '/');
  await page.evaluate(async () => { window.seamless = await import('/pkg/index.mjs'); });

  if (benchFile) {
    const ms = await page.evaluate(async (url) => {
      const t = await window.seamless.load(document.getElementById('c'), url, { preserveDrawingBuffer: false });
      const gl = document.getElementById('c').getContext('webgl2');
      const frames = 200;
      t.seek(0.5);
      gl.finish();
      const start = performance.now();
      for (let i = 0; i < frames; ++i) {
        t.seek(i / (frames - 1));
        gl.finish();
      }
      const mean = (performance.now() - start) / frames;
      const info = t.info;
      t.dispose();
      return { mean, info };
    }, '/bench/' + path.basename(benchFile));
    console.log(`web bench: ${path.basename(benchFile)}: ${ms.info.vertexCount} vertices, ${ms.info.triangleCount} triangles, ` +
      `256x256 canvas, seek + draw + gl.finish: ${ms.mean.toFixed(2)} ms a frame (mean of 200)`);
  } else {
    // Frames against seamless-play's, on WebGL 2 and on WebGL 1, each in a page of its own (Emscripten's GL
    // library caches glGetString per module, so one page's transitions share a WebGL version).
    for (const webgl of [2, 1]) {
      if (webgl === 1) {
        await page.goto(origin + '/');
        await page.evaluate(async () => { window.seamless = await import('/pkg/index.mjs'); });
      }
      const version = await page.evaluate(async (v) => {
        const old = document.getElementById('c');
        const canvas = document.createElement('canvas');
        canvas.width = old.width;
        canvas.height = old.height;
        old.replaceWith(canvas);
        canvas.id = 'c';
        window.t = await window.seamless.load(canvas, '/work/cross.seam', { preserveDrawingBuffer: true, webglVersion: v });
        return [window.t.info.webglVersion, window.t.info.rendererGles];
      }, webgl);
      if (version[0] !== webgl) failures.push(`asked for WebGL ${webgl}, got a WebGL ${version[0]} context`);
      else if (version[1] !== webgl + 1) failures.push(`WebGL ${webgl}: the renderer took its GLES ${version[1]} path, not ${webgl + 1}`);
      else console.log(`web test: WebGL ${webgl}: the renderer's GLES ${version[1]} path`);
      for (const p of ['0', '0.5', '1']) {
        const result = await page.evaluate(async ([progress, png]) => {
          window.t.seek(Number(progress));
          return await (0, eval)('(' + png.fn + ')')(png.url);
        }, [p, { fn: pagePsnr.toString(), url: `/work/play_t${p}.png` }]);
        const what = `WebGL ${webgl}, progress ${p}`;
        if (result.error) failures.push(`${what}: ${result.error}`);
        else if (!(result.psnr >= kMinPsnr)) failures.push(`${what}: PSNR ${result.psnr.toFixed(2)} dB against seamless-play, below ${kMinPsnr}`);
        else console.log(`web test: ${what}: PSNR ${result.psnr.toFixed(2)} dB against seamless-play`);
      }
      await page.evaluate(() => window.t.dispose());
    }

    // Bad input: rejected promises carrying the runtime's message.
    const bad = [
      ['truncated.seam', /truncated|too small|size|header/i],
      ['newer_major.seam', /version/i],
      ['wrong_size.seam', /^seamless: image decode failed: IMAG section: the image is 256x256 but META says 255x256$/],
      ['missing.seam', /cannot fetch .*missing\.seam: HTTP 404/],
    ];
    for (const [file, expected] of bad) {
      const message = await page.evaluate(async (url) => {
        try {
          await window.seamless.load(document.getElementById('c'), url);
          return null;
        } catch (e) {
          return String(e && e.message);
        }
      }, '/work/' + file);
      if (message === null) failures.push(`${file}: load() resolved`);
      else if (!expected.test(message) || !message.startsWith('seamless: ')) failures.push(`${file}: message "${message}" does not match ${expected}`);
      else console.log(`web test: ${file}: rejected with "${message}"`);
    }

    // The demo: its button plays the transition to its end.
    const demo = await browser.context.newPage();
    demo.on('pageerror', (e) => pageErrors.push('demo: ' + e.message));
    await demo.goto(origin + '/demo/index.html');
    await demo.waitForFunction(() => window.transition || window.loadError, null, { timeout: 30000 });
    const loadError = await demo.evaluate(() => window.loadError || null);
    if (loadError) failures.push(`demo: ${loadError}`);
    else {
      await demo.click('#toggle');
      const started = await demo.evaluate(() => window.transition.playing);
      await demo.waitForFunction(() => window.lastEnd !== undefined, null, { timeout: 30000 });
      const end = await demo.evaluate(() => ({ last: window.lastEnd, progress: window.transition.progress }));
      if (!started || end.last !== 1 || end.progress !== 1) failures.push(`demo: after a click playing=${started}, ended at ${JSON.stringify(end)}`);
      else console.log('web test: demo: the button played the transition to progress 1');
    }
  }
  if (pageErrors.length) failures.push('page errors: ' + pageErrors.join('; '));
} catch (e) {
  failures.push(e && e.stack ? e.stack : String(e));
} finally {
  if (browser) await browser.close();
  server.close();
}
for (const f of failures) console.error('web test: FAILED: ' + f);
process.exit(failures.length ? 1 : 0);
