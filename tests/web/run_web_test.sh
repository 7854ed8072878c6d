#!/usr/bin/env bash
# run_web_test.sh BAKE PLAY PACKAGE_DIR WORK_DIR: the ctest driver of tests/web/web_test.mjs. Bakes the
# bundled Cross example with its image, renders seamless-play's frames at progress 0, 0.5 and 1 (256 x 256,
# its default camera), makes a truncated copy and a copy claiming major version 2, then runs the browser test.
set -euo pipefail
bake="$1" play="$2" package="$3" work="$4"
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
rm -rf "$work"
mkdir -p "$work/frames"
"$bake" "$root/examples/cross/cross.png" "$root/examples/cross/cross.obj" -o "$work/cross.seam" --embed-image -q
"$play" "$work/cross.seam" --t 0 --t 0.5 --t 1 --size 256x256 -o "$work/frames" >/dev/null
cp "$work/frames/frame_000_t0.000.png" "$work/play_t0.png"
cp "$work/frames/frame_001_t0.500.png" "$work/play_t0.5.png"
cp "$work/frames/frame_002_t1.000.png" "$work/play_t1.png"
head -c 100 "$work/cross.seam" >"$work/truncated.seam"
# Bytes 4-5: version_major (docs/format.md), little-endian.
cp "$work/cross.seam" "$work/newer_major.seam"
printf '\x02\x00' | dd of="$work/newer_major.seam" bs=1 seek=4 conv=notrunc status=none
# The package folder is one npm accepts, with the module and its types in it.
packed="$(cd "$work" && npm pack --dry-run --json "$package" 2>/dev/null)"
for f in index.mjs index.d.ts seamless_wasm.mjs seamless_wasm.wasm package.json; do
  grep -q "\"path\": \"$f\"" <<<"$packed" || { echo "web test: FAILED: npm pack leaves out $f" >&2; exit 1; }
done
exec node "$here/web_test.mjs" "$package" "$root/web/demo" "$work"
