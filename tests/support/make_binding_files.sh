#!/usr/bin/env bash
# make_binding_files.sh BAKE PLAY WORK_DIR: the files the bindings' tests (tests/web, tests/qt) compare and
# refuse, in a fresh WORK_DIR: cross.seam (the bundled Cross example with its image), seamless-play's frames
# of it at progress 0, 0.5 and 1 (256 x 256, its default camera) as play_t0.png, play_t0.5.png, play_t1.png,
# truncated.seam (its first 100 bytes), newer_major.seam (claiming major version 2) and wrong_size.seam (META
# says the image is 255 pixels wide, the embedded PNG is 256: the checksum made to agree, so that only the
# renderer's image-size rule refuses it).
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
# META's image width (payload offset 48) one less, and the checksum (header offset 36) over the rest again
# (docs/format.md).
python3 - "$work/cross.seam" "$work/wrong_size.seam" <<'PY'
import struct, sys, zlib
b = bytearray(open(sys.argv[1], "rb").read())
offset = struct.unpack_from("<I", b, 8)[0]
for _ in range(struct.unpack_from("<I", b, 32)[0]):
    tag, size = struct.unpack_from("<4sI", b, offset)
    if tag == b"META":
        struct.pack_into("<I", b, offset + 8 + 48, struct.unpack_from("<I", b, offset + 8 + 48)[0] - 1)
    offset += 8 + (size + 3) // 4 * 4
struct.pack_into("<I", b, 36, zlib.crc32(bytes(b[:36] + b[40:])))
open(sys.argv[2], "wb").write(b)
PY
