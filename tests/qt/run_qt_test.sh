#!/usr/bin/env bash
# run_qt_test.sh BAKE PLAY QT_ITEM_TESTS DEMO WORK_DIR: the ctest driver of qt_item_test.cpp. Bakes the bundled
# Cross example with its image, renders seamless-play's frames at progress 0, 0.5 and 1 (256 x 256), makes a
# truncated copy and one claiming major version 2, then runs the test in a real X server (Xvfb; Mesa GL),
# and the demo program itself for 3 s: it must still be running, with nothing on stderr but Qt's notices.
set -euo pipefail
bake="$1" play="$2" tests="$3" demo="$4" work="$5"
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
xvfb-run -a -s "-screen 0 1024x768x24" "$tests"
status=0
timeout 3 xvfb-run -a "$demo" "$work/cross.seam" 2>"$work/demo.err" || status=$?
if [ "$status" != 124 ] || grep -v "^QStandardPaths: " "$work/demo.err" | grep -q .; then
  echo "qt test: FAILED: seamless-qt-demo exited with $status (124 = still running after 3 s):" >&2
  cat "$work/demo.err" >&2
  exit 1
fi
echo "qt test: seamless-qt-demo ran for 3 s"
