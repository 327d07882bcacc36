"""A small PNG decoder of its own (zlib and the PNG specification's filters),
so that the tests read the CLI's files without Shadelab's or OpenImageIO's
reader. Reads 8-bit greyscale, RGB and RGBA images, not interlaced."""
import struct
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"


def chunks(data):
    """(type, payload) of every chunk, in order."""
    if data[:8] != SIGNATURE:
        raise ValueError("not a PNG file")
    at = 8
    while at < len(data):
        (length,) = struct.unpack(">I", data[at:at + 4])
        kind = data[at + 4:at + 8].decode("ascii")
        yield kind, data[at + 8:at + 8 + length]
        at += 12 + length


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def read_png(path):
    """(width, height, channels, rows): rows is a list of bytes objects, one per row."""
    with open(path, "rb") as f:
        data = f.read()
    idat = b""
    for kind, payload in chunks(data):
        if kind == "IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", payload)
            if depth != 8 or interlace != 0:
                raise ValueError(f"only 8-bit non-interlaced PNG, got depth {depth}, interlace {interlace}")
            channels = {0: 1, 2: 3, 6: 4}[color]
        elif kind == "IDAT":
            idat += payload
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            upper_left = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 0xFF
            elif kind == 2:
                line[i] = (line[i] + up) & 0xFF
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 0xFF
            elif kind == 4:
                line[i] = (line[i] + _paeth(left, up, upper_left)) & 0xFF
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def rgb_bytes(path):
    """The image's RGB bytes, rows from the top, 3 per pixel."""
    width, height, channels, rows = read_png(path)
    if channels == 3:
        return width, height, b"".join(rows)
    out = bytearray()
    for row in rows:
        for x in range(width):
            px = row[x * channels:(x + 1) * channels]
            out += px[:3] if channels == 4 else px * 3
    return width, height, bytes(out)


def text_chunks(path):
    """The text of every tEXt, zTXt and iTXt chunk: {keyword: text}."""
    with open(path, "rb") as f:
        data = f.read()
    texts = {}
    for kind, payload in chunks(data):
        if kind == "tEXt":
            key, _, value = payload.partition(b"\0")
            texts[key.decode("latin-1")] = value.decode("latin-1")
        elif kind == "zTXt":
            key, _, rest = payload.partition(b"\0")
            texts[key.decode("latin-1")] = zlib.decompress(rest[1:]).decode("latin-1")
        elif kind == "iTXt":
            key, _, rest = payload.partition(b"\0")
            compressed, rest = rest[0], rest[2:]
            _language, _, rest = rest.partition(b"\0")
            _translated, _, value = rest.partition(b"\0")
            texts[key.decode("latin-1")] = (zlib.decompress(value) if compressed else value).decode("utf-8")
    return texts
