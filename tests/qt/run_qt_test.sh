#!/usr/bin/env bash
# run_qt_test.sh BAKE PLAY QT_ITEM_TESTS DEMO WORK_DIR: the ctest driver of qt_item_test.cpp. Makes its files
# (tests/support/make_binding_files.sh), then runs the test in a real X server (Xvfb; Mesa GL), and the demo
# program itself for 3 s: it must still be running, with nothing on stderr but Qt's notices.
set -euo pipefail
bake="$1" play="$2" tests="$3" demo="$4" work="$5"
"$(dirname "$0")/../support/make_binding_files.sh" "$bake" "$play" "$work"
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
