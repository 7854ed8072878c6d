#!/usr/bin/env bash
# make_binding_files.sh BAKE PLAY WORK_DIR: the files the bindings' tests (tests/web, tests/qt) compare and
# refuse, in a fresh WORK_DIR: cross.seam (the bundled Cross example with its image), seamless-play's frames
# of it at progress 0, 0.5 and 1 (256 x 256, its default camera) as play_t0.png, play_t0.5.png, play_t1.png,
# truncated.seam (its first 100 bytes) and newer_major.seam (claiming major version 2).
set -euo pipefail
bake="$1" play="$2" work="$3"
root="$(cd "$(dirname "$0")/../.." && pwd)"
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
