"""Run logs in MCAP: one message per control tick on each topic, log time = simulated time.

Topics (package ``fcrepro``, protobuf with the schema embedded as a FileDescriptorSet, so that the
Foxglove app opens and plots them; every per-joint or per-axis quantity is a repeated field):

======================  =========================================================================
``/config``             one JSON message: the resolved parameters, setup, case, seed, version
``/encoder``            ``position``: the quantised motor position per joint (m or rad, link side)
``/compensator``        ``f``, ``f_m``, ``f_d``, ``f_phi`` (N or N·m), ``q``, ``alpha`` (1/s),
                        ``w``, ``static`` per joint
``/force_sensor``       ``force``: f_e, the hand's force on the grip per axis (N)
``/hand``               ``planned_position`` per axis (m), ``beat_index`` (−1 in the lead-in)
``/truth``              ``end_effector_position``, ``end_effector_velocity`` per axis,
                        ``transmission_force`` and ``friction_force`` per joint,
                        ``motor_position`` per joint (unquantised), ``actuator_force``
                        per joint (f plus the controller's gravity compensation)
======================  =========================================================================

Writing uses the Foxglove SDK's MCAP writer (Rust; zstd chunks), about four times cheaper per
message than the pure-Python ``mcap`` writer (0.8 vs 3.2 µs, measured): a run has about half a
million messages. Reading uses the ``mcap`` package for the file's summary and
:mod:`sims.mcap_index` to cut each topic's messages from the chunks in one vectorised pass (CRCs
validated). Messages are encoded with
numpy in one pass: every field is a packed repeated ``double``/``bool`` or an ``sfixed32``, so a
topic's messages all have one fixed layout; :func:`read_log` checks that layout against protobuf's
own decoding of the first message of each topic.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import re
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

from sims.errors import UserError
from sims.files import atomic_path, no_room
from sims.mcap_index import (
    check_data_section,
    chunk_records,
    fixed_size_payloads,
    message_indexes,
)

if TYPE_CHECKING:  # pandas is imported where frames are made: a simulation never needs it
    import pandas as pd

PACKAGE = "fcrepro"

#: Topic → message name and its fields (name, protobuf type). Field numbers follow the order.
TOPICS: dict[str, tuple[str, tuple[tuple[str, str], ...]]] = {
    "/encoder": ("Encoder", (("position", "double"),)),
    "/compensator": (
        "Compensator",
        (
            ("f", "double"),
            ("f_m", "double"),
            ("f_d", "double"),
            ("f_phi", "double"),
            ("q", "double"),
            ("alpha", "double"),
            ("w", "double"),
            ("static", "bool"),
        ),
    ),
    "/force_sensor": ("ForceSensor", (("force", "double"),)),
    "/hand": ("Hand", (("planned_position", "double"), ("beat_index", "sfixed32"))),
    "/truth": (
        "Truth",
        (
            ("end_effector_position", "double"),
            ("end_effector_velocity", "double"),
            ("transmission_force", "double"),
            ("friction_force", "double"),
            ("motor_position", "double"),
            ("actuator_force", "double"),
        ),
    ),
}

_PB_TYPE = {
    "double": descriptor_pb2.FieldDescriptorProto.TYPE_DOUBLE,
    "bool": descriptor_pb2.FieldDescriptorProto.TYPE_BOOL,
    "sfixed32": descriptor_pb2.FieldDescriptorProto.TYPE_SFIXED32,
}


def file_descriptor_set() -> bytes:
    """The FileDescriptorSet of every topic's message, as MCAP's protobuf schema data."""
    fd = descriptor_pb2.FileDescriptorProto(name="fcrepro.proto", package=PACKAGE, syntax="proto3")
    for name, fields in TOPICS.values():
        msg = fd.message_type.add(name=name)
        for number, (field, kind) in enumerate(fields, start=1):
            label = (
                descriptor_pb2.FieldDescriptorProto.LABEL_OPTIONAL
                if kind == "sfixed32"
                else descriptor_pb2.FieldDescriptorProto.LABEL_REPEATED
            )
            msg.field.add(name=field, number=number, type=_PB_TYPE[kind], label=label)
    return descriptor_pb2.FileDescriptorSet(file=[fd]).SerializeToString()


def _layout(topic: str, counts: Mapping[str, int]) -> np.dtype:
    """The byte layout of one message: per field its tag, (length) and values."""
    spec = []
    for number, (field, kind) in enumerate(TOPICS[topic][1], start=1):
        if kind == "sfixed32":
            spec += [(f"_t{number}", "u1"), (field, "<i4")]
            continue
        n = counts[field]
        size = n * (8 if kind == "double" else 1)
        if not 0 < size < 128:
            raise ValueError(f"{topic}.{field}: {n} values do not fit the one-byte length layout")
        spec += [(f"_t{number}", "u1"), (f"_l{number}", "u1")]
        spec.append((field, "<f8" if kind == "double" else "u1", (n,)))
    return np.dtype(spec)


def encode(topic: str, columns: Mapping[str, np.ndarray]) -> list[bytes]:
    """Encode a topic's messages: ``columns[field]`` has shape (n_messages, n) or (n_messages,)."""
    arrays = {k: np.asarray(v) for k, v in columns.items()}
    counts = {k: (1 if v.ndim == 1 else v.shape[1]) for k, v in arrays.items()}
    dtype = _layout(topic, counts)
    n_msgs = len(next(iter(arrays.values())))
    rec = np.zeros(n_msgs, dtype=dtype)
    for number, (field, kind) in enumerate(TOPICS[topic][1], start=1):
        values = arrays[field]
        if kind == "sfixed32":
            rec[f"_t{number}"] = (number << 3) | 5  # wire type 5: 32-bit
            rec[field] = values
            continue
        rec[f"_t{number}"] = (number << 3) | 2  # wire type 2: length-delimited (packed)
        rec[f"_l{number}"] = counts[field] * (8 if kind == "double" else 1)
        rec[field] = values.reshape(n_msgs, counts[field])
    raw = rec.tobytes()
    size = dtype.itemsize
    return [raw[i : i + size] for i in range(0, n_msgs * size, size)]


def write_log(
    path: str | os.PathLike, config: Mapping, time_s: np.ndarray, topics: Mapping[str, Mapping]
) -> None:
    """Write a run's log to ``path`` atomically (a temporary file renamed on success).

    Parameters
    ----------
    config
        The ``/config`` message (JSON-serialisable).
    time_s
        The control ticks' simulated times, shape (n_ticks,).
    topics
        Topic → field → values per tick (see :data:`TOPICS`).
    """
    import foxglove
    from foxglove.mcap import MCAPCompression, MCAPWriteOptions

    fds = file_descriptor_set()
    with atomic_path(path) as tmp, _writer_errors() as failed:
        ctx = foxglove.Context()
        options = MCAPWriteOptions(compression=MCAPCompression.Zstd, compression_threads=0)
        writer = foxglove.open_mcap(tmp, allow_overwrite=True, context=ctx, writer_options=options)
        cfg_channel = foxglove.Channel(
            "/config",
            message_encoding="json",
            schema=foxglove.Schema(name="fcrepro.Config", encoding="jsonschema", data=b"{}"),
            context=ctx,
        )
        channels, payloads = [], []
        for topic, (name, _) in TOPICS.items():
            schema = foxglove.Schema(name=f"{PACKAGE}.{name}", encoding="protobuf", data=fds)
            channels.append(
                foxglove.Channel(topic, message_encoding="protobuf", schema=schema, context=ctx)
            )
            payloads.append(encode(topic, topics[topic]))
        log_ns = np.round(np.asarray(time_s) * 1e9).astype(np.int64).tolist()
        cfg_channel.log(json.dumps(config, sort_keys=True).encode(), log_time=log_ns[0])
        logs = [c.log for c in channels]
        pairs = list(zip(logs, payloads, strict=True))
        try:
            for i, t in enumerate(log_ns):
                for log, data in pairs:
                    log(data[i], log_time=t)
                if failed:
                    raise no_room(path, _os_reason(failed[0]))
        finally:
            try:
                writer.close()
            except RuntimeError as e:  # the writer's last flush; the first error names the cause
                if not failed:
                    raise no_room(path, _os_reason(str(e))) from None
        if failed:
            raise no_room(path, _os_reason(failed[0]))


def _os_reason(message: str) -> str:
    """The operating system's words in the Foxglove writer's error (its Rust ``Debug`` text)."""
    found = re.search(r'message: "([^"]+)"', message)
    return found.group(1) if found else message


#: Where the Foxglove SDK reports a message its sink could not write (its Rust target
#: ``foxglove::log_sink_set``, through Python's ``logging``), and how the report begins.
_SINK_LOGGER, _SINK_FAILED = "foxglove.log_sink_set", "error logging message"


@contextlib.contextmanager
def _writer_errors() -> Iterator[list[str]]:
    """The messages the Foxglove SDK's writer could not write, collected instead of printed.

    Its writer does not raise when a write fails (a full disk): it logs a warning a message
    (half a million lines for a session) and fails only at ``close``. Collected here, so that
    :func:`write_log` stops at the first one; the SDK's other reports pass as before."""
    failed: list[str] = []

    def collect(record: logging.LogRecord) -> bool:
        message = record.getMessage()
        if message.startswith(_SINK_FAILED):
            failed.append(message)
            return False
        return True

    logger = logging.getLogger(_SINK_LOGGER)
    logger.addFilter(collect)
    try:
        yield failed
    finally:
        logger.removeFilter(collect)


def to_frame(time_s: np.ndarray, columns: Mapping[str, np.ndarray]) -> pd.DataFrame:
    """One topic's columns as :func:`read_log` returns them: indexed by ``time_s``, a field with
    several values per message split into ``field_0``, ``field_1``, …"""
    out: dict[str, np.ndarray] = {}
    for field, values in columns.items():
        values = np.asarray(values)
        if values.ndim == 1:
            out[field] = values
        elif values.shape[1] == 1:
            out[field] = values[:, 0]
        else:
            for j in range(values.shape[1]):
                out[f"{field}_{j}"] = values[:, j]
    import pandas as pd

    return pd.DataFrame(out, index=pd.Index(np.asarray(time_s), name="time_s"))


def message_class(schema_name: str, schema_data: bytes):
    """The protobuf message class of a schema embedded in a log (a FileDescriptorSet)."""
    pool = descriptor_pool.DescriptorPool()
    for f in descriptor_pb2.FileDescriptorSet.FromString(schema_data).file:
        pool.Add(f)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(schema_name))


class LogError(UserError):
    """A log that cannot be read: missing, damaged (truncated, corrupt) or of another package
    version. ``path`` names the file."""

    def __init__(self, path: str | os.PathLike, reason: str) -> None:
        self.path, self.reason = os.fspath(path), reason
        super().__init__(f"log {self.path}: {reason}")


@contextlib.contextmanager
def damaged_logs_removed() -> Iterator[None]:
    """For workflow jobs that read logs: a damaged log is removed, so that the workflow's next
    run simulates it again (Snakemake reruns a job whose output is missing); the error says so."""
    try:
        yield
    except LogError as e:
        if Path(e.path).exists() and not e.reason.startswith("does not exist"):
            Path(e.path).unlink()
            raise LogError(
                e.path, f"{e.reason}; removed it: run the workflow again to simulate it anew"
            ) from None
        raise


def read_log(
    path: str | os.PathLike,
    topics: list[str] | None = None,
    start_s: float | None = None,
    end_s: float | None = None,
) -> tuple[dict, dict[str, pd.DataFrame]]:
    """Read a run's log: its ``/config`` and a DataFrame per topic.

    Each DataFrame is indexed by ``time_s``; a field with several values per message becomes
    columns ``field_0``, ``field_1``, … (a single value: ``field``). CRCs are validated.
    ``start_s`` and ``end_s`` limit the messages to [start_s, end_s) of simulated time, reading
    only the chunks that overlap it (the ``/config`` message is always read).

    Raises
    ------
    LogError
        If the file is missing, damaged (truncated, a CRC mismatch, not MCAP) or not a log of
        this package; the message names the file.
    """
    if not Path(path).is_file():
        raise LogError(path, "does not exist (or is not a file)")
    try:
        return _read_log(path, topics, start_s, end_s)
    except LogError:
        raise
    except ValueError as e:  # the framing checks of sims.mcap_index, the layout checks of _decode
        raise LogError(path, f"is damaged or not a log of this package: {e}") from None
    except Exception as e:  # mcap's EndOfFile, InvalidMagic, CRCValidationError, struct.error …
        raise LogError(path, f"is damaged ({type(e).__name__}: {e})") from None


def _read_log(
    path: str | os.PathLike,
    topics: list[str] | None,
    start_s: float | None,
    end_s: float | None,
) -> tuple[dict, dict[str, pd.DataFrame]]:
    """:func:`read_log` through the chunk and message indexes (:mod:`sims.mcap_index`)."""
    from mcap.reader import make_reader

    start = None if start_s is None else round(start_s * 1e9)
    end = None if end_s is None else round(end_s * 1e9)
    config: dict = {}
    parts: dict[int, tuple[list, list]] = {}
    with open(path, "rb") as f:
        check_data_section(f)
        summary = make_reader(f).get_summary()
        if summary is None or not summary.chunk_indexes:
            raise ValueError("no summary section (truncated, or not written by this package)")
        channels = summary.channels
        wanted = {
            cid
            for cid, c in channels.items()
            if c.topic == "/config" or topics is None or c.topic in topics
        }
        for index in summary.chunk_indexes:
            outside = (start is not None and index.message_end_time < start) or (
                end is not None and index.message_start_time >= end
            )
            if outside and config:
                continue
            entries = {c: e for c, e in message_indexes(f, index).items() if c in wanted}
            if not entries:
                continue
            data = chunk_records(f, index)
            for cid, e in entries.items():
                if channels[cid].topic == "/config":
                    config = json.loads(fixed_size_payloads(data, e["offset"][:1])[0].tobytes())
                    continue
                t = e["log_time"]
                keep = np.ones(len(t), bool) if start is None else t >= start
                if end is not None:
                    keep &= t < end
                if keep.any():
                    parts.setdefault(cid, ([], []))[0].append(t[keep])
                    parts[cid][1].append(fixed_size_payloads(data, e["offset"][keep]))
    frames = {}
    for cid, (times, payloads) in parts.items():
        schema = summary.schemas[channels[cid].schema_id]
        topic = channels[cid].topic
        frames[topic] = _decode(
            topic, np.concatenate(payloads), np.concatenate(times), schema.name, schema.data
        )
    return config, frames


def _decode(topic: str, payloads: np.ndarray, log_ns: np.ndarray, name: str, data: bytes):
    """A topic's messages, an (n, size) byte array, as a frame; the layout checked against
    protobuf's own decoding of the first message."""
    cls = message_class(name, data)
    logged = [f.name for f in cls.DESCRIPTOR.fields]
    expected = [field for field, _ in TOPICS[topic][1]]
    if logged != expected:
        raise ValueError(
            f"{topic} has fields {logged}, this package writes {expected}: the log comes from "
            "another version of the package; run the simulation again"
        )
    first = cls.FromString(payloads[0].tobytes())
    counts = {
        field: len(getattr(first, field)) for field, kind in TOPICS[topic][1] if kind != "sfixed32"
    }
    dtype = _layout(topic, counts)
    if payloads.shape[1] != dtype.itemsize:
        raise ValueError(f"{topic}: messages of unexpected size; not a log of this package")
    rec = np.ascontiguousarray(payloads).view(dtype)[:, 0]
    columns: dict[str, np.ndarray] = {}
    for field, kind in TOPICS[topic][1]:
        values = rec[field]
        if kind == "sfixed32":
            if values[0] != getattr(first, field):
                raise ValueError(f"{topic}.{field}: layout check against protobuf failed")
            columns[field] = values.astype(np.int64)
            continue
        if not np.array_equal(values[0].astype(float), np.asarray(getattr(first, field), float)):
            raise ValueError(f"{topic}.{field}: layout check against protobuf failed")
        columns[field] = values.astype(bool) if kind == "bool" else values
    if len(log_ns) > 1 and (np.diff(log_ns.astype(np.int64)) < 0).any():  # written in time order
        order = np.argsort(log_ns, kind="stable")
        log_ns, columns = log_ns[order], {k: v[order] for k, v in columns.items()}
    return to_frame(log_ns / 1e9, columns)
