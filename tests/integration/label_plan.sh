#!/usr/bin/env bash
# trot colortable label-plan: the label-tool script that repaints the simulator's labels of three
# rendered images (region clicks, brush dabs), run through the tool itself; the masks the tool
# writes must reach the asked share of every colour's pixels with almost nothing painted wrong,
# and the counted actions must be the script's lines. A label that is no colour is refused.
set -euo pipefail
trot="$1"
venue="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$trot" venue render --venue "$venue" --out "$work/v" --seed 3 --train 3 --test 1 > /dev/null
mkdir -p "$work/labels"
"$trot" colortable label-plan --images "$work/v/train" --yuv-png -o "$work/session.txt" --recall 0.95 > "$work/plan.json"
"$trot" colortable label --images "$work/v/train" --yuv-png --labels "$work/labels" --script "$work/session.txt" \
  --no-window > /dev/null
python3 - "$work" <<'PY'
import json, sys, zlib, struct, os
work = sys.argv[1]
plan = json.load(open(f"{work}/plan.json"))
lines = [l.split()[0] for l in open(f"{work}/session.txt")]
assert plan["region_clicks"] == lines.count("region"), plan
assert plan["brush_dabs"] == lines.count("brush"), plan
assert plan["colour_choices"] == lines.count("color"), plan
assert plan["region_clicks"] > 0 and plan["brush_dabs"] > 0, plan

def gray(path):  # 8-bit one-channel PNG rows
    data = open(path, "rb").read()
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
    raw, rows, prev, i = zlib.decompress(idat), [], bytearray(w), 0
    for _ in range(h):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + w])
        i += 1 + w
        for x in range(w):
            a = line[x - 1] if x else 0
            b = prev[x]
            c = prev[x - 1] if x else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + ((a + b) >> 1)) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return b"".join(rows)

wrong = painted = 0
for name in sorted(os.listdir(f"{work}/v/train")):
    if not name.endswith(".labels.png"):
        continue
    truth, got = gray(f"{work}/v/train/{name}"), gray(f"{work}/labels/{name}")
    for colour in set(truth) - {0}:
        total = sum(1 for t in truth if t == colour)
        hit = sum(1 for t, g in zip(truth, got) if t == colour and g == colour)
        assert hit >= 0.95 * total - 1, (name, colour, hit, total)
    painted += sum(1 for g in got if g)
    wrong += sum(1 for t, g in zip(truth, got) if g and g != t)
assert wrong <= 0.01 * painted, (wrong, painted)
PY
python3 - "$work/v/train/frame0000.labels.png" <<'PY'
import sys, zlib, struct
data = open(sys.argv[1], "rb").read()
w, h = struct.unpack(">II", data[16:24])
raw = b"".join(b"\0" + bytes([11] * w) for _ in range(h))
def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) + \
      chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY
if "$trot" colortable label-plan --images "$work/v/train" --yuv-png -o "$work/bad.txt" > /dev/null 2> "$work/bad.err"; then
  echo "a label of no colour was accepted"; exit 1
fi
grep -q "frame0000.labels.png" "$work/bad.err"
echo "label plan: ok"
