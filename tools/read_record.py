#!/usr/bin/env python3
"""Reads a sense log of aibo-robot --record or aibo-import-images (docs/record.md).

Standard library only, and for the zstd chunks the `zstandard` module if it is
installed, else the `zstd` command-line tool (Debian's zstd package) run once
per chunk. Use it as a module:

    from read_record import SenseLog
    log = SenseLog("run.slog")
    print(log.meta)
    for chunk in log.chunks("sensor"):
        vec = log.sensor_vector(chunk)         # [(primitive_id, first_frame, [4 values])]
    for chunk in log.chunks("image"):
        layers = log.image_vector(chunk)       # {'H': {...,'data': bytes}, 'M': ..., ...}

or from the command line:

    tools/read_record.py run.slog                 # a summary
    tools/read_record.py run.slog --chunks        # every chunk: offset, kind, time, size
    tools/read_record.py run.slog --truth         # the true pose and ball, CSV
    tools/read_record.py run.slog --commands      # the effector's outputs, CSV
    tools/read_record.py run.slog --image 0 --pgm y.pgm   # image 0's layer H, Y band
"""

import json
import shutil
import struct
import subprocess
import sys
import zlib

try:
    import zstandard  # type: ignore
except ImportError:  # the zstd tool instead
    zstandard = None

KINDS = {1: "meta", 2: "sensor", 3: "image", 4: "commands", 5: "truth", 6: "index", 7: "end"}
FILE_MAGIC = b"AIBOSLOG"
FOOTER_MAGIC = b"AIBOSIDX"
CHUNK = struct.Struct("<IHHqIIIIII")  # 40 bytes: see docs/record.md
FOOTER = struct.Struct("<8sQII")      # 24 bytes
INDEX_ENTRY = struct.Struct("<QqHHI")  # 24 bytes
COMMAND = struct.Struct("<qIIiI")       # 24 bytes
TRUTH = struct.Struct("<qdddIIdd")      # 56 bytes
EFFECTOR_KINDS = {0: "joint", 1: "ear", 2: "led"}
LAYERS = "HMLC"


class BadLog(Exception):
    """The file is not a whole sense log; the message gives the byte offset."""


def _decompress(data, size):
    if zstandard is not None:
        return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
    if shutil.which("zstd") is None:
        raise RuntimeError("neither the zstandard module nor the zstd tool is installed")
    return subprocess.run(["zstd", "-d", "-c", "-q"], input=data, stdout=subprocess.PIPE,
                          check=True).stdout


class Chunk:
    def __init__(self, offset, kind, codec, time_us, raw_size, stored_size):
        self.offset, self.kind, self.codec = offset, kind, codec
        self.time_us, self.raw_size, self.stored_size = time_us, raw_size, stored_size

    @property
    def kind_name(self):
        return KINDS.get(self.kind, "unknown")


class SenseLog:
    def __init__(self, path):
        self.path = path
        with open(path, "rb") as f:
            self._data = f.read()
        d = self._data
        if len(d) < 16 or d[:8] != FILE_MAGIC:
            raise BadLog("byte 0: expected the magic AIBOSLOG of a sense log")
        version, = struct.unpack_from("<I", d, 8)
        if version != 1:
            raise BadLog("byte 8: expected format version 1, found %d" % version)
        if len(d) < 16 + FOOTER.size:
            raise BadLog("byte %d: expected the footer, the file ends: truncated" % len(d))
        magic, index_offset, crc, _ = FOOTER.unpack_from(d, len(d) - FOOTER.size)
        if magic != FOOTER_MAGIC or zlib.crc32(d[len(d) - FOOTER.size:len(d) - 8]) != crc:
            raise BadLog("byte %d: expected the footer (magic AIBOSIDX): truncated or corrupt"
                         % (len(d) - FOOTER.size))
        index = self._chunk_at(index_offset)
        if index.kind != 6:
            raise BadLog("byte %d: expected the index chunk" % index_offset)
        payload = self.payload(index)
        self._chunks = []
        for i in range(len(payload) // INDEX_ENTRY.size):
            offset, _, _, _, _ = INDEX_ENTRY.unpack_from(payload, i * INDEX_ENTRY.size)
            self._chunks.append(self._chunk_at(offset))
        self.meta = json.loads(self.payload(self._chunks[0]).decode("utf-8"))

    def _chunk_at(self, offset):
        d = self._data
        if offset + CHUNK.size > len(d):
            raise BadLog("byte %d: expected a chunk header, the file ends" % offset)
        (magic, kind, codec, time_us, raw_size, stored_size, _seq, payload_crc, _res,
         header_crc) = CHUNK.unpack_from(d, offset)
        if magic != 0x4B4E4843 or zlib.crc32(d[offset:offset + 36]) != header_crc:
            raise BadLog("byte %d: expected a chunk header (magic CHNK, checksum)" % offset)
        start = offset + CHUNK.size
        if zlib.crc32(d[start:start + stored_size]) != payload_crc:
            raise BadLog("byte %d: the chunk's payload checksum does not match: corrupt" % start)
        return Chunk(offset, kind, codec, time_us, raw_size, stored_size)

    def chunks(self, kind=None):
        return [c for c in self._chunks if kind is None or c.kind_name == kind]

    def payload(self, chunk):
        start = chunk.offset + CHUNK.size
        stored = self._data[start:start + chunk.stored_size]
        return stored if chunk.codec == 0 else _decompress(stored, chunk.raw_size)

    def sensor_vector(self, chunk):
        """The OSensorFrameVectorData: (primitiveID, frameNumber, [value of each frame])."""
        p = self.payload(chunk)
        info_offset, info_size, _, num = struct.unpack_from("<IIII", p, 20)
        out = []
        for k in range(num):
            _, prim, frame, nframes, fsize, doff, _, _ = struct.unpack_from(
                "<8I", p, info_offset + k * info_size)
            values = [struct.unpack_from("<i", p, doff + f * fsize)[0] for f in range(nframes)]
            out.append((prim, frame, values))
        return out

    def image_vector(self, chunk):
        """The OFbkImageVectorData's four layers: type, frame, width, height, bytes."""
        p = self.payload(chunk)
        info_offset, info_size, _, num = struct.unpack_from("<IIII", p, 20)
        layers = {}
        for k in range(num):
            typ, prim, frame, doff, dsize, w, h, _ = struct.unpack_from(
                "<8I", p, info_offset + k * info_size)
            layers[LAYERS[k]] = {"type": typ, "frame": frame, "width": w, "height": h,
                                 "bands": dsize // (w * h), "data": p[doff:doff + dsize]}
        return layers

    def commands(self):
        for c in self.chunks("commands"):
            p = self.payload(c)
            for i in range(len(p) // COMMAND.size):
                at, prim, kind, value, _ = COMMAND.unpack_from(p, i * COMMAND.size)
                yield at, prim, EFFECTOR_KINDS.get(kind, str(kind)), value

    def truth(self):
        for c in self.chunks("truth"):
            at, x, y, heading, has_ball, _, bx, by = TRUTH.unpack(self.payload(c))
            yield at, x, y, heading, bool(has_ball), bx, by


def band(layer, index):
    """One band (0 Y, 1 Cr, 2 Cb, 3 Y_LH, 4 Y_HL, 5 Y_HH) of a layer as rows of bytes."""
    w, bands, data = layer["width"], layer["bands"], layer["data"]
    return [data[(y * bands + index) * w:(y * bands + index + 1) * w] for y in range(layer["height"])]


def main(argv):
    import argparse
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("log")
    parser.add_argument("--chunks", action="store_true", help="list every chunk")
    parser.add_argument("--truth", action="store_true", help="the true pose and ball as CSV")
    parser.add_argument("--commands", action="store_true", help="the effector's outputs as CSV")
    parser.add_argument("--image", type=int, help="image number N (from 0)")
    parser.add_argument("--pgm", help="with --image: write its layer H's Y band as a PGM")
    args = parser.parse_args(argv)
    try:
        log = SenseLog(args.log)
    except BadLog as e:
        print("read_record.py: %s: %s" % (args.log, e), file=sys.stderr)
        return 2
    if args.chunks:
        for c in log.chunks():
            print("%10d %-8s %12.6f s %8d bytes (%d stored)" % (
                c.offset, c.kind_name, c.time_us / 1e6, c.raw_size, c.stored_size))
    elif args.truth:
        print("time_s,x_mm,y_mm,heading_rad,has_ball,ball_x_mm,ball_y_mm")
        for at, x, y, h, hb, bx, by in log.truth():
            print("%.6f,%.2f,%.2f,%.5f,%d,%.2f,%.2f" % (at / 1e6, x, y, h, hb, bx, by))
    elif args.commands:
        print("time_s,primitive,kind,value")
        for at, prim, kind, value in log.commands():
            print("%.6f,%d,%s,%d" % (at / 1e6, prim, kind, value))
    elif args.image is not None:
        layer = log.image_vector(log.chunks("image")[args.image])["H"]
        rows = band(layer, 0)
        if args.pgm:
            with open(args.pgm, "wb") as f:
                f.write(b"P5\n%d %d\n255\n" % (layer["width"], layer["height"]) + b"".join(rows))
        print("image %d: layer H %d x %d, frame %d" % (args.image, layer["width"],
                                                      layer["height"], layer["frame"]))
    else:
        print(json.dumps(log.meta))
        counts = {}
        for c in log.chunks():
            counts[c.kind_name] = counts.get(c.kind_name, 0) + 1
        print(", ".join("%d %s" % (n, k) for k, n in counts.items()))
        print("decompressing with %s" % ("the zstandard module" if zstandard else "zstd -d"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
