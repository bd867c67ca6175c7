#!/usr/bin/env python3
"""Seeds of fuzz_checkpoint (tests/fuzz/corpus/checkpoint/) from real checkpoint.txt files.

usage: make_checkpoint_corpus.py OUTDIR NAME=CHECKPOINT [NAME=CHECKPOINT ...]

A real checkpoint holds ~1 500 points per profile (~400 kB): every fuzz iteration would parse all of
them. Each profile is thinned to every k-th point (ends kept, still a valid profile), the point count
of its header line fixed and the CRC-32 line recomputed, so the seed is accepted by the reader.
From each thinned seed come damaged variants the reader must refuse: truncated (no checksum line),
one character altered (checksum mismatch), a NaN distance and a point count larger than the file
(both with a correct checksum, so the parser itself has to refuse them).
"""
import os
import sys
import zlib

KEEP_EVERY = 60


def with_crc(body: bytes) -> bytes:
    return body + b"crc32 %08x\n" % (zlib.crc32(body) & 0xffffffff)


def thin(text: str) -> str:
    lines = text.splitlines()
    assert lines[-1].startswith("crc32 "), "not a checkpoint"
    lines = lines[:-1]
    out, i = [], 0
    while i < len(lines):
        ln = lines[i]
        if ln.startswith("profile "):
            parts = ln.split()
            n = int(parts[-1])
            pts = lines[i + 1:i + 1 + n]
            kept = pts[::KEEP_EVERY]
            if kept[-1] != pts[-1]:
                kept.append(pts[-1])
            out.append(" ".join(parts[:-1] + [str(len(kept))]))
            out.extend(kept)
            i += 1 + n
        else:
            out.append(ln)
            i += 1
    return "\n".join(out) + "\n"


def main():
    outdir = sys.argv[1]
    os.makedirs(outdir, exist_ok=True)
    for arg in sys.argv[2:]:
        name, path = arg.split("=", 1)
        body = thin(open(path).read()).encode()
        good = with_crc(body)
        variants = {
            name + ".txt": good,
            name + "_truncated.txt": good[: len(good) * 2 // 3],
            name + "_altered.txt": good.replace(b"distance_km ", b"distance_km 9", 1),
            name + "_nan_distance.txt": with_crc(
                b"\n".join(b"distance_km nan" if ln.startswith(b"distance_km ") else ln
                           for ln in body.split(b"\n"))),
            name + "_huge_count.txt": with_crc(body.replace(b"profile wheel 0 0 ", b"profile wheel 0 0 99999999", 1)),
        }
        for fn, data in variants.items():
            with open(os.path.join(outdir, fn), "wb") as f:
                f.write(data)


if __name__ == "__main__":
    main()
