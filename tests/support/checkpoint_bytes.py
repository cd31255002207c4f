"""The checkpoint frame (apps/io/include/pfsph_io/checkpoint_frame.hpp) in Python, for tests that
make or check checkpoint files byte by byte."""
import struct

HEADER_SIZE = 512
MAGIC = b"PFSPHCKP"


def fnv1a64(data):
    h = 14695981039346656037
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def frame(payload):
    """A header of format version 1 around `payload`."""
    header = bytearray(HEADER_SIZE)
    header[0:8] = MAGIC
    header[8:40] = struct.pack("<IIQQQ", 1, HEADER_SIZE, len(payload), fnv1a64(payload), 0)
    header[32:40] = struct.pack("<Q", fnv1a64(header))
    return bytes(header) + payload


def frame_fault(data):
    """Why the framed bytes `data` would be refused (magic, length, payload checksum), else None."""
    if len(data) < HEADER_SIZE or data[:8] != MAGIC:
        return "no checkpoint header"
    length, checksum = struct.unpack_from("<QQ", data, 16)
    if length != len(data) - HEADER_SIZE:
        return f"payload of {len(data) - HEADER_SIZE} bytes, header says {length}"
    if fnv1a64(data[HEADER_SIZE:]) != checksum:
        return "payload checksum mismatch"
    return None
