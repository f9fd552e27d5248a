"""Reading a fixed-layout MCAP log in a few vectorised passes, through its indexes.

``mcap``'s reader yields one Python object per message (about 6 µs each: a Setup B session has a
million). This package's logs have, per topic, messages of one fixed size (:mod:`sims.log`) and
carry the MCAP summary (chunk indexes) and each chunk's message indexes, so a topic's messages can
be cut from each decompressed chunk at the offsets its message index lists, as one array: the
records' framing is checked, every chunk's CRC validated (``zlib.crc32``), and anything unexpected
raises ``ValueError`` (the caller names the file). The data section's CRC (the Data End record's)
is checked over the whole file first (:func:`check_data_section`), so that damage in a chunk a
reader does not decompress is found too. Layout of the records: the MCAP specification,
https://mcap.dev/spec (Chunk, MessageIndex and Message records).
"""

from __future__ import annotations

import os
import struct
import zlib
from typing import BinaryIO

import numpy as np

__all__ = [
    "MESSAGE_HEADER_BYTES",
    "check_data_section",
    "chunk_records",
    "fixed_size_payloads",
    "message_indexes",
]

#: A Message record before its data: opcode (1), record length (8), channel id (2), sequence (4),
#: log time (8), publish time (8).
MESSAGE_HEADER_BYTES = 31
_CHUNK, _MESSAGE_INDEX, _MESSAGE, _FOOTER, _DATA_END = 0x06, 0x07, 0x05, 0x02, 0x0F
#: The Footer record (opcode, length 20, summary start, summary offset start, summary CRC) and the
#: magic after it; the Data End record (opcode, length 4, data section CRC).
_FOOTER_BYTES, _MAGIC_BYTES, _DATA_END_BYTES = 29, 8, 13


def check_data_section(f: BinaryIO) -> None:
    """Check the CRC of the data section (every byte from the file's start to its Data End
    record) against the one that record holds; ``ValueError`` if it differs or the framing is
    not there. A CRC of 0 (not written) is not checked."""
    f.seek(0, os.SEEK_END)
    size = f.tell()
    if size < _MAGIC_BYTES * 2 + _FOOTER_BYTES + _DATA_END_BYTES:
        raise ValueError("too short for an MCAP file")
    f.seek(size - _MAGIC_BYTES - _FOOTER_BYTES)
    opcode, length, summary_start, _, _ = struct.unpack("<BQQQI", f.read(_FOOTER_BYTES))
    if opcode != _FOOTER or length != 20 or summary_start > size:
        raise ValueError("no footer record at the end (truncated?)")
    end = (summary_start or size - _MAGIC_BYTES - _FOOTER_BYTES) - _DATA_END_BYTES
    f.seek(end)
    opcode, length, expected = struct.unpack("<BQI", f.read(_DATA_END_BYTES))
    if opcode != _DATA_END or length != 4:
        raise ValueError("no data end record before the summary")
    f.seek(0)
    if expected == 0:
        return
    crc, left = 0, end
    while left:
        block = f.read(min(left, 1 << 22))
        if not block:
            raise ValueError("the data section ends early")
        crc, left = zlib.crc32(block, crc), left - len(block)
    f.seek(0)
    if crc != expected:
        raise ValueError("the data section's CRC does not match: bytes in it were changed")


_ENTRY = np.dtype([("log_time", "<u8"), ("offset", "<u8")])


def chunk_records(f: BinaryIO, index) -> bytes:
    """The uncompressed records of the chunk that ``index`` (an ``mcap`` ChunkIndex) points to,
    its CRC checked."""
    import zstandard

    f.seek(index.chunk_start_offset)
    raw = f.read(index.chunk_length)
    if len(raw) != index.chunk_length or raw[0] != _CHUNK:
        raise ValueError("a chunk is truncated or not where its index says")
    _, _, size, crc = np.frombuffer(raw, "<u8,<u8,<u8,<u4", 1, 9)[0]  # times, size, CRC
    pos = 9 + 28
    (n,) = np.frombuffer(raw, "<u4", 1, pos)
    compression = raw[pos + 4 : pos + 4 + int(n)].decode()
    pos += 4 + int(n)
    (length,) = np.frombuffer(raw, "<u8", 1, pos)
    data = raw[pos + 8 : pos + 8 + int(length)]
    if compression == "zstd":
        data = zstandard.ZstdDecompressor().decompress(data, max_output_size=int(size))
    elif compression:
        raise ValueError(f"chunk compression {compression!r} is not supported")
    if len(data) != size or (crc and zlib.crc32(data) != crc):
        raise ValueError("a chunk's CRC or size does not match (the file is damaged)")
    return data


def message_indexes(f: BinaryIO, index) -> dict[int, np.ndarray]:
    """Channel id → (log_time, offset) of each of the chunk's messages on it, in write order."""
    f.seek(index.chunk_start_offset + index.chunk_length)
    raw = f.read(index.message_index_length)
    if len(raw) != index.message_index_length:
        raise ValueError("the message indexes are truncated")
    out, pos = {}, 0
    while pos < len(raw):
        (length,) = np.frombuffer(raw, "<u8", 1, pos + 1)
        if raw[pos] == _MESSAGE_INDEX:
            (channel,) = np.frombuffer(raw, "<u2", 1, pos + 9)
            (n,) = np.frombuffer(raw, "<u4", 1, pos + 11)
            out[int(channel)] = np.frombuffer(raw, _ENTRY, int(n) // _ENTRY.itemsize, pos + 15)
        pos += 9 + int(length)
    return out


def fixed_size_payloads(data: bytes, offsets: np.ndarray) -> np.ndarray:
    """The data of the Message records at ``offsets`` in a chunk's records, all of one size, as an
    (n, size) uint8 array. Raises ValueError if a record is not a message or the sizes differ."""
    buf = np.frombuffer(data, np.uint8)
    offsets = offsets.astype(np.int64)
    if len(offsets) == 0:
        return np.empty((0, 0), np.uint8)
    if offsets.max() + 9 > len(buf) or (buf[offsets] != _MESSAGE).any():
        raise ValueError("a message index points outside its chunk or not at a message")
    lengths = buf[offsets[:, None] + np.arange(1, 9)].copy().view("<u8")[:, 0]
    if (lengths != lengths[0]).any():
        raise ValueError("messages of unequal size on a fixed-layout topic")
    size = int(lengths[0]) - (MESSAGE_HEADER_BYTES - 9)
    starts = offsets + MESSAGE_HEADER_BYTES
    if starts[-1] + size > len(buf):
        raise ValueError("a message runs past the end of its chunk")
    steps = np.diff(starts)
    if len(steps) and (steps == steps[0]).all() and steps[0] >= size:
        # one message a tick on every topic: evenly spaced, a strided view needs no index array
        view = np.lib.stride_tricks.as_strided(
            buf[int(starts[0]) :], shape=(len(starts), size), strides=(int(steps[0]), 1)
        )
        return view.copy()
    return buf[starts[:, None] + np.arange(size)]
