#!/usr/bin/env bash
# run_qt_test.sh BAKE PLAY QT_ITEM_TESTS WORK_DIR: the ctest driver of qt_item_test.cpp. Bakes the bundled
# Cross example with its image, renders seamless-play's frames at progress 0, 0.5 and 1 (256 x 256), makes a
# truncated copy and one claiming major version 2, then runs the test in a real X server (Xvfb; Mesa GL).
set -euo pipefail
bake="$1" play="$2" tests="$3" work="$4"
root="$(cd "$(dirname "$0")/../.." && pwd)"
rm -rf "$work"
mkdir -p "$work/frames"
"$bake" "$root/examples/cross/cross.png" "$root/examples/cross/cross.obj" -o "$work/cross.seam" --embed-image -q
"$play" "$work/cross.seam" --t 0 --t 0.5 --t 1 --size 256x256 -o "$work/frames" >/dev/null
cp "$work/frames/frame_000_t0.000.png" "$work/play_t0.png"
cp "$work/frames/frame_001_t0.500.png" "$work/play_t0.5.png"
cp "$work/frames/frame_002_t1.000.png" "$work/play_t1.png"
head -c 100 "$work/cross.seam" >"$work/truncated.seam"
cp "$work/cross.seam" "$work/newer_major.seam"
printf '\x02\x00' | dd of="$work/newer_major.seam" bs=1 seek=4 conv=notrunc status=none  # version_major
export SEAMLESS_QT_WORK="$work" QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1
exec xvfb-run -a -s "-screen 0 1024x768x24" "$tests"
