"""Write ROS 2 bags in the layout rosbag2 (Jazzy, storage plugin ``mcap``) writes.

A bag is a folder holding ``<name>_0.mcap`` and ``metadata.yaml``. The MCAP file
uses profile ``ros2``; each message type has one ``ros2msg`` schema whose text is
built like rosbag2's ``LocalMessageDefinitionSource``; each topic is a ``cdr``
channel whose metadata carries ``offered_qos_profiles`` and ``topic_type_hash``.

The writer flushes every finished chunk to the OS at once, and finishes a chunk
at least every ``flush_interval_s`` seconds of wall time, so a recorder killed
without warning leaves a file whose completed chunks a streaming reader can
read. :func:`recover_bag` turns such a folder into a finalised bag.

No ROS imports here: this module is used by the recorder node, the launcher and
the analysis tools alike.
"""
from __future__ import annotations

import fcntl
import math
import os
import re
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple

import yaml
from mcap.records import Channel, Message, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer
from sd2_common.fileio import atomic_write_text

LIBRARY = "sd2_bag.mcap_bag (python mcap writer, rosbag2 layout)"
SEPARATOR = "=" * 80
METADATA_FILE = "metadata.yaml"
METADATA_VERSION = 9
DEFAULT_CHUNK_SIZE = 128 * 1024
# Message record overhead inside a chunk: opcode 1 + length 8 + channel 2 +
# sequence 4 + log time 8 + publish time 8.
_MESSAGE_RECORD_OVERHEAD = 31
# rmw's RMW_DURATION_INFINITE as nanoseconds (sec 9223372036, nsec 854775807).
INFINITE_NS = 9223372036854775807

PRIMITIVE_TYPES = frozenset({
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16",
    "uint16", "int32", "uint32", "int64", "uint64", "string", "wstring"})
# Same pattern as rosbag2's MSG_FIELD_TYPE_REGEX: the first word of a line, with
# an optional array suffix, followed by white space. Comment lines start with
# '#', bounded strings ("string<=5") are not matched (both have no dependency).
_MSG_FIELD_TYPE = re.compile(r"(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+")
_ROS_NAME = r"[a-zA-Z][a-zA-Z0-9_]*"
_TYPE_NAME = re.compile(rf"^({_ROS_NAME})/(?:({_ROS_NAME})/)?({_ROS_NAME})$")


def split_type_name(type_name: str) -> Tuple[str, str, str]:
    """'pkg/msg/Type' or 'pkg/Type' -> ('pkg', 'msg', 'Type')."""
    m = _TYPE_NAME.match(type_name)
    if m is None:
        raise ValueError(f"invalid ROS type name {type_name!r}; expected 'pkg/msg/Type'")
    return m.group(1), m.group(2) or "msg", m.group(3)


def parse_msg_dependencies(text: str, package: str) -> List[str]:
    """Types ('pkg/Type') that a .msg text refers to, sorted as rosbag2 sorts them."""
    deps = set()
    for m in _MSG_FIELD_TYPE.finditer(text):
        name = m.group(1)
        if name in PRIMITIVE_TYPES:
            continue
        if name == "Header":  # rosidl shorthand, always std_msgs/Header
            deps.add("std_msgs/Header")
        elif "/" in name:
            parts = name.split("/")
            # 'pkg/msg/Type' in a field is legal too; the schema names it 'pkg/Type'.
            deps.add(f"{parts[0]}/{parts[-1]}")
        else:
            deps.add(f"{package}/{name}")
    return sorted(deps)


class MessageDefinitionSource:
    """Finds .msg texts under ``<prefix>/share/<pkg>/msg`` and builds schema texts.

    ``prefixes`` defaults to AMENT_PREFIX_PATH; ``package_msg_dirs`` maps a
    package to a folder of .msg files and takes precedence (for source trees
    that are not installed, e.g. in tests).
    """

    def __init__(self, prefixes: Optional[Sequence[str | os.PathLike]] = None,
                 package_msg_dirs: Optional[Mapping[str, str | os.PathLike]] = None) -> None:
        if prefixes is None:
            prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
            # The PyPI-wheel venv is a ROS prefix too, but sourcing a workspace drops it.
            if sys.prefix not in prefixes:
                prefixes.append(sys.prefix)
        self._prefixes = [Path(p) for p in prefixes]
        self._pkg_dirs = {k: Path(v) for k, v in (package_msg_dirs or {}).items()}
        self._cache: Dict[str, str] = {}

    def msg_text(self, type_name: str) -> str:
        pkg, ns, typ = split_type_name(type_name)
        key = f"{pkg}/{ns}/{typ}"
        if key in self._cache:
            return self._cache[key]
        candidates = []
        if pkg in self._pkg_dirs and ns == "msg":
            candidates.append(self._pkg_dirs[pkg] / f"{typ}.msg")
        candidates += [p / "share" / pkg / ns / f"{typ}.msg" for p in self._prefixes]
        for c in candidates:
            if c.is_file():
                text = c.read_text(encoding="utf-8")
                self._cache[key] = text
                return text
        raise FileNotFoundError(
            f"no definition for {type_name}; looked in {[str(c) for c in candidates]} "
            "(is the package's prefix on AMENT_PREFIX_PATH?)")

    def full_text(self, type_name: str, max_depth: int = 50) -> str:
        """Return the root .msg text, then each dependency, as rosbag2 concatenates them.

        Dependencies depth first, each once, each after a line of 80 '=' and
        'MSG: pkg/Type'.
        """
        seen: set = set()

        def append(name: str, depth: int) -> str:
            if depth <= 0:
                raise ValueError(f"recursion too deep resolving {type_name}")
            text = self.msg_text(name)
            pkg = split_type_name(name)[0]
            out = text
            for dep in parse_msg_dependencies(text, pkg):
                if dep not in seen:
                    seen.add(dep)
                    out += "\n" + SEPARATOR + "\n" + f"MSG: {dep}\n" + append(dep, depth - 1)
            return out

        return append(type_name, max_depth)


# ---------------------------------------------------------------- QoS as YAML
_HISTORY = ("keep_last", "keep_all", "system_default", "unknown")
_RELIABILITY = ("reliable", "best_effort", "system_default", "best_available", "unknown")
_DURABILITY = ("volatile", "transient_local", "system_default", "best_available", "unknown")
_LIVELINESS = ("automatic", "manual_by_topic", "system_default", "best_available", "unknown")


@dataclass(frozen=True)
class QosProfile:
    """A publisher's offered QoS, policy names as rmw's *_to_str give them."""

    history: str = "keep_last"
    depth: int = 10
    reliability: str = "reliable"
    durability: str = "volatile"
    deadline_ns: int = INFINITE_NS
    lifespan_ns: int = INFINITE_NS
    liveliness: str = "automatic"
    liveliness_lease_duration_ns: int = INFINITE_NS
    avoid_ros_namespace_conventions: bool = False

    def __post_init__(self) -> None:
        for value, allowed, what in ((self.history, _HISTORY, "history"),
                                     (self.reliability, _RELIABILITY, "reliability"),
                                     (self.durability, _DURABILITY, "durability"),
                                     (self.liveliness, _LIVELINESS, "liveliness")):
            if value not in allowed:
                raise ValueError(f"QoS {what} {value!r} not in {allowed}")
        for name in ("depth", "deadline_ns", "lifespan_ns", "liveliness_lease_duration_ns"):
            v = getattr(self, name)
            if not isinstance(v, int) or v < 0:
                raise ValueError(f"QoS {name} must be a non-negative int, got {v!r}")


def _duration_yaml(ns: int, indent: str) -> str:
    sec, nsec = divmod(ns, 1_000_000_000)
    return f"\n{indent}  sec: {sec}\n{indent}  nsec: {nsec}"


def qos_profiles_yaml(profiles: Sequence[QosProfile]) -> str:
    """Return the ``offered_qos_profiles`` string rosbag2 Jazzy writes.

    YAML::Dump of a sequence, policy names as strings, durations as sec/nsec,
    no final newline.
    """
    items = []
    for p in profiles:
        items.append(
            f"- history: {p.history}\n"
            f"  depth: {p.depth}\n"
            f"  reliability: {p.reliability}\n"
            f"  durability: {p.durability}\n"
            f"  deadline:{_duration_yaml(p.deadline_ns, '  ')}\n"
            f"  lifespan:{_duration_yaml(p.lifespan_ns, '  ')}\n"
            f"  liveliness: {p.liveliness}\n"
            f"  liveliness_lease_duration:{_duration_yaml(p.liveliness_lease_duration_ns, '  ')}\n"
            f"  avoid_ros_namespace_conventions: {'true' if p.avoid_ros_namespace_conventions else 'false'}")
    return "\n".join(items) if items else "[]"


# ---------------------------------------------------------------- metadata.yaml
@dataclass
class TopicInfo:
    name: str
    type: str                       # 'pkg/msg/Type'
    offered_qos_profiles: str = ""
    type_description_hash: str = ""
    message_count: int = 0


class _QuotedDumper(yaml.SafeDumper):
    pass


def _str_representer(dumper: yaml.SafeDumper, data: str):
    # Multi-line strings (the QoS YAML) double-quoted, as yaml-cpp writes them.
    style = '"' if "\n" in data else None
    return dumper.represent_scalar("tag:yaml.org,2002:str", data, style=style)


_QuotedDumper.add_representer(str, _str_representer)


def metadata_dict(topics: Sequence[TopicInfo], relative_file: str, start_ns: int,
                  end_ns: int, compression: str = "") -> dict:
    """Return the ``rosbag2_bagfile_information`` mapping (version 9) of a one-file bag."""
    count = sum(t.message_count for t in topics)
    duration = max(0, end_ns - start_ns) if count else 0
    start = start_ns if count else 0
    return {"rosbag2_bagfile_information": {
        "version": METADATA_VERSION,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": duration},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": count,
        "topics_with_message_count": [
            {"topic_metadata": {"name": t.name, "type": t.type,
                                "serialization_format": "cdr",
                                "offered_qos_profiles": t.offered_qos_profiles,
                                "type_description_hash": t.type_description_hash},
             "message_count": t.message_count} for t in topics],
        # rosbag2's own file compression (rosbag2_compression); MCAP chunk
        # compression is a storage detail and is not recorded here.
        "compression_format": compression,
        "compression_mode": "FILE" if compression else "",
        "relative_file_paths": [relative_file],
        "files": [{"path": relative_file,
                   "starting_time": {"nanoseconds_since_epoch": start},
                   "duration": {"nanoseconds": duration},
                   "message_count": count}],
        "custom_data": {},
        "ros_distro": "jazzy",
    }}


def write_metadata(bag_dir: str | os.PathLike, meta: dict) -> Path:
    """Write metadata.yaml atomically (temp file in the same folder + os.replace)."""
    bag_dir = Path(bag_dir)
    text = yaml.dump(meta, Dumper=_QuotedDumper, sort_keys=False, default_flow_style=False,
                     width=1 << 20)
    atomic_write_text(bag_dir / METADATA_FILE, text)
    return bag_dir / METADATA_FILE


def read_metadata(bag_dir: str | os.PathLike) -> dict:
    """Read the ``rosbag2_bagfile_information`` mapping of a bag folder."""
    path = Path(bag_dir) / METADATA_FILE
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict) or "rosbag2_bagfile_information" not in data:
        raise ValueError(f"{path} is not a rosbag2 metadata file")
    return data["rosbag2_bagfile_information"]


# ---------------------------------------------------------------- writer
class BagWriter:
    """One-file rosbag2 MCAP bag writer.

    Not a ROS object: the recorder node feeds it serialized (CDR) messages.
    All public methods are thread safe.
    """

    def __init__(self, bag_dir: str | os.PathLike, name: Optional[str] = None,
                 chunk_size: int = DEFAULT_CHUNK_SIZE, compression: str = "zstd",
                 flush_interval_s: float = 1.0,
                 definitions: Optional[MessageDefinitionSource] = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        if not isinstance(chunk_size, int) or not 1024 <= chunk_size <= 64 * 1024 * 1024:
            raise ValueError(f"chunk_size must be an int in [1 KiB, 64 MiB], got {chunk_size!r}")
        comp = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4,
                "none": CompressionType.NONE}.get(compression)
        if comp is None:
            raise ValueError(f"compression must be 'zstd', 'lz4' or 'none', got {compression!r}")
        if not (isinstance(flush_interval_s, (int, float)) and math.isfinite(flush_interval_s)
                and flush_interval_s > 0):
            raise ValueError(f"flush_interval_s must be finite and > 0, got {flush_interval_s!r}")
        self.bag_dir = Path(bag_dir)
        if self.bag_dir.exists() and (not self.bag_dir.is_dir() or any(self.bag_dir.iterdir())):
            raise ValueError(f"bag folder {self.bag_dir} exists and is not empty")
        self.bag_dir.mkdir(parents=True, exist_ok=True)
        self.name = name or self.bag_dir.resolve().name
        if not self.name or "/" in self.name:
            raise ValueError(f"invalid bag name {self.name!r}")
        self.relative_file = f"{self.name}_0.mcap"
        self.path = self.bag_dir / self.relative_file
        self._definitions = definitions or MessageDefinitionSource()
        self._chunk_size = chunk_size
        self._flush_interval = float(flush_interval_s)
        self._clock = clock
        self._lock = threading.Lock()
        self._file = open(self.path, "wb")
        # Held while the file is open; the OS drops it when the writer's process dies however it dies (kill -9
        # included), so a reader can tell an abandoned bag (recover it) from one still being written (leave it).
        fcntl.flock(self._file.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        # The mcap Writer never closes a chunk by itself (huge chunk_size): we
        # close chunks here, so each one reaches the OS as soon as it is done.
        self._writer = Writer(self._file, chunk_size=1 << 62, compression=comp)
        self._writer.start(profile="ros2", library=LIBRARY)
        self._file.flush()
        self._schemas: Dict[str, int] = {}
        self._schema_text: Dict[str, str] = {}
        self._channels: Dict[str, int] = {}
        self._topics: Dict[str, TopicInfo] = {}
        self._pending_bytes = 0
        self._pending_messages = 0
        self._last_flush = clock()
        self._start_ns: Optional[int] = None
        self._end_ns: Optional[int] = None
        self._closed = False
        self.chunks_written = 0
        # messages already handed to the OS in finished chunks
        self.flushed_message_count = 0

    # -- topics
    def add_topic(self, name: str, type_name: str, qos_profiles_yaml: str = "",
                  type_hash: str = "", schema_text: Optional[str] = None) -> None:
        """Register a topic ('/x', 'pkg/msg/Type').

        The schema text comes from the .msg files unless given. Adding a known topic again
        with the same type is a no-op.
        """
        if not isinstance(name, str) or not name.startswith("/"):
            raise ValueError(f"topic name must be an absolute name, got {name!r}")
        pkg, ns, typ = split_type_name(type_name)
        full_type = f"{pkg}/{ns}/{typ}"
        with self._lock:
            self._check_open()
            if name in self._topics:
                if self._topics[name].type != full_type:
                    raise ValueError(f"topic {name} already has type {self._topics[name].type}")
                return
            # The schema text is resolved now (a missing .msg is an error here),
            # but schema and channel go into the file with the first message:
            # a topic that never carries a message is not in the bag at all, so
            # metadata.yaml counts agree with what any reader finds.
            if full_type not in self._schema_text:
                self._schema_text[full_type] = schema_text if schema_text is not None else \
                    self._definitions.full_text(full_type)
            self._topics[name] = TopicInfo(name, full_type, qos_profiles_yaml, type_hash)

    @property
    def topics(self) -> Dict[str, TopicInfo]:
        with self._lock:
            return {k: TopicInfo(**vars(v)) for k, v in self._topics.items()}

    @property
    def message_count(self) -> int:
        with self._lock:
            return sum(t.message_count for t in self._topics.values())

    # -- messages
    def write(self, topic: str, data: bytes, log_time_ns: int,
              publish_time_ns: Optional[int] = None) -> None:
        """Append one serialized message; log_time_ns is the receive time."""
        if not isinstance(data, (bytes, bytearray, memoryview)):
            raise ValueError(f"data must be bytes, got {type(data).__name__}")
        if publish_time_ns is None:
            publish_time_ns = log_time_ns
        for v, what in ((log_time_ns, "log_time_ns"), (publish_time_ns, "publish_time_ns")):
            if not isinstance(v, int) or not 0 <= v < 2 ** 64:
                raise ValueError(f"{what} must be an int in [0, 2^64), got {v!r}")
        with self._lock:
            self._check_open()
            channel = self._channels.get(topic)
            if channel is None:
                info = self._topics.get(topic)
                if info is None:
                    raise ValueError(f"unknown topic {topic!r}; call add_topic first")
                channel = self._register_channel(info)
            self._writer.add_message(channel_id=channel, log_time=log_time_ns,
                                     data=bytes(data), publish_time=publish_time_ns)
            self._topics[topic].message_count += 1
            self._start_ns = log_time_ns if self._start_ns is None else min(self._start_ns, log_time_ns)
            self._end_ns = log_time_ns if self._end_ns is None else max(self._end_ns, log_time_ns)
            self._pending_bytes += len(data) + _MESSAGE_RECORD_OVERHEAD
            self._pending_messages += 1
            if (self._pending_bytes >= self._chunk_size
                    or self._clock() - self._last_flush >= self._flush_interval):
                self._flush_locked()

    def _register_channel(self, info: "TopicInfo") -> int:
        if info.type not in self._schemas:
            text = self._schema_text[info.type]
            self._schemas[info.type] = self._writer.register_schema(
                name=info.type, encoding="ros2msg", data=text.encode("utf-8"))
            self._pending_bytes += len(text)
        channel = self._writer.register_channel(
            topic=info.name, message_encoding="cdr", schema_id=self._schemas[info.type],
            metadata={"offered_qos_profiles": info.offered_qos_profiles,
                      "topic_type_hash": info.type_description_hash})
        self._channels[info.name] = channel
        return channel

    def flush_if_due(self) -> bool:
        """Close the open chunk if it holds messages older than flush_interval_s.

        Call it from a timer so a quiet topic does not keep data in memory.
        """
        with self._lock:
            if self._closed or not self._pending_messages:
                return False
            if self._clock() - self._last_flush < self._flush_interval:
                return False
            self._flush_locked()
            return True

    def flush(self) -> None:
        """Close the open chunk (if it holds messages) and hand it to the OS."""
        with self._lock:
            self._check_open()
            self._flush_locked()

    def _flush_locked(self) -> None:
        if self._pending_messages:
            self.chunks_written += 1
        self._writer.flush()      # finishes the chunk, writes its indexes, flushes
        self.flushed_message_count = sum(t.message_count for t in self._topics.values())
        self._pending_bytes = 0
        self._pending_messages = 0
        self._last_flush = self._clock()

    def _check_open(self) -> None:
        if self._closed:
            raise ValueError(f"bag {self.bag_dir} is closed")

    # -- end
    def close(self) -> Path:
        """Finish the MCAP (summary, footer), fsync it, write metadata.yaml.

        Returns the metadata path. Calling it twice is harmless.
        """
        with self._lock:
            if self._closed:
                return self.bag_dir / METADATA_FILE
            if self._pending_messages:
                self.chunks_written += 1
            self._writer.finish()
            self._file.flush()
            os.fsync(self._file.fileno())
            self._file.close()
            self._closed = True
            meta = metadata_dict([t for t in self._topics.values() if t.message_count > 0],
                                 self.relative_file,
                                 self._start_ns or 0, self._end_ns or 0)
            return write_metadata(self.bag_dir, meta)

    @property
    def closed(self) -> bool:
        return self._closed

    def __enter__(self) -> "BagWriter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# ---------------------------------------------------------------- reading and recovery
@dataclass
class PartialRead:
    """What a streaming read of a (possibly truncated) MCAP file found."""

    schemas: Dict[int, Schema] = field(default_factory=dict)
    channels: Dict[int, Channel] = field(default_factory=dict)
    messages: List[Message] = field(default_factory=list)
    complete: bool = False          # the footer was reached
    error: str = ""                 # why reading stopped early, if it did


def iter_records_tolerant(path: str | os.PathLike, validate_crcs: bool = True
                          ) -> Tuple[Iterator, List[str]]:
    """Yield the records of an MCAP file in file order; stop quietly at a damaged tail.

    Returns (iterator, errors): after iterating, ``errors`` holds the reason
    reading stopped early (empty if the file was read to its footer).
    """
    errors: List[str] = []

    def gen():
        with open(path, "rb") as f:
            reader = StreamReader(f, validate_crcs=validate_crcs,
                                  record_size_limit=1 << 31)
            it = reader.records
            while True:
                try:
                    rec = next(it)
                except StopIteration:
                    return
                # A killed writer leaves a half-written record at the end; any
                # error while parsing it (EOF, bad length, CRC, zstd) means the
                # rest of the file is unreadable, not that the read failed.
                except Exception as e:  # noqa: BLE001
                    errors.append(f"{type(e).__name__}: {e}")
                    return
                yield rec

    return gen(), errors


def iter_bag_messages(files: Sequence[str | os.PathLike], topics: Optional[Sequence[str]] = None,
                      errors: Optional[List[str]] = None) -> Iterator[Tuple[Schema, Channel, Message]]:
    """Yield (schema, channel, message) of every readable message of the files.

    In file order, tolerating a damaged tail (its reason goes into `errors`).
    Messages on a channel without a known schema are skipped.
    """
    for f in files:
        schemas: Dict[int, Schema] = {}
        channels: Dict[int, Channel] = {}
        it, errs = iter_records_tolerant(f)
        for rec in it:
            if isinstance(rec, Schema):
                schemas[rec.id] = rec
            elif isinstance(rec, Channel):
                channels[rec.id] = rec
            elif isinstance(rec, Message):
                ch = channels.get(rec.channel_id)
                if ch is None or ch.schema_id not in schemas or (topics and ch.topic not in topics):
                    continue
                yield schemas[ch.schema_id], ch, rec
        if errors is not None:
            errors.extend(errs)


def read_partial(path: str | os.PathLike) -> PartialRead:
    """Schemas, channels and messages of every readable record of an MCAP file."""
    from mcap.records import Footer
    out = PartialRead()
    it, errors = iter_records_tolerant(path)
    for rec in it:
        if isinstance(rec, Schema):
            out.schemas[rec.id] = rec
        elif isinstance(rec, Channel):
            out.channels[rec.id] = rec
        elif isinstance(rec, Message):
            out.messages.append(rec)
        elif isinstance(rec, Footer):
            out.complete = True
    out.error = errors[0] if errors else ""
    return out


@dataclass
class RecoveryReport:
    bag_dir: Path
    message_count: int
    topics: Dict[str, int]
    was_complete: bool
    error: str
    partial_copy: Optional[Path]


def find_mcap_files(bag_dir: str | os.PathLike) -> List[Path]:
    return sorted(p for p in Path(bag_dir).glob("*.mcap") if p.is_file())


def find_bag(path: str | os.PathLike) -> Path:
    """Find the bag folder (or .mcap file) for a run folder, a bag folder or a file."""
    p = Path(path)
    if p.is_file() and p.suffix == ".mcap":
        return p
    for cand in (p / "bag", p):
        if cand.is_dir() and find_mcap_files(cand):
            return cand
    raise FileNotFoundError(f"no rosbag2 MCAP bag in {p} (looked in {p / 'bag'} and {p})")


def recover_bag(bag_dir: str | os.PathLike, keep_partial: bool = True,
                compression: str = "zstd") -> RecoveryReport:
    """Make a finalised bag of a folder whose recorder died (reindex).

    Reads every readable message of the folder's .mcap file with a streaming
    reader, rewrites it as a complete MCAP (summary, footer) under the same
    name and writes metadata.yaml. The damaged original is kept as
    ``<file>.partial`` unless keep_partial is False.
    """
    bag_dir = Path(bag_dir)
    files = find_mcap_files(bag_dir)
    if len(files) != 1:
        raise ValueError(f"expected one .mcap file in {bag_dir}, found {[f.name for f in files]}")
    src = files[0]
    data = read_partial(src)
    name = src.name[:-len("_0.mcap")] if src.name.endswith("_0.mcap") else src.stem
    with tempfile.TemporaryDirectory(prefix=".recover.", dir=bag_dir) as tmp:
        out_dir = Path(tmp) / "bag"
        writer = BagWriter(out_dir, name=name, compression=compression)
        for ch in sorted(data.channels.values(), key=lambda c: c.id):
            schema = data.schemas.get(ch.schema_id)
            if schema is None:
                continue
            writer.add_topic(ch.topic, schema.name,
                             ch.metadata.get("offered_qos_profiles", ""),
                             ch.metadata.get("topic_type_hash", ""),
                             schema_text=schema.data.decode("utf-8"))
        topic_of = {c.id: c.topic for c in data.channels.values() if c.schema_id in data.schemas}
        for m in data.messages:
            if m.channel_id in topic_of:
                writer.write(topic_of[m.channel_id], m.data, m.log_time, m.publish_time)
        writer.close()
        partial_copy = None
        if keep_partial:
            partial_copy = src.with_name(src.name + ".partial")
            os.replace(src, partial_copy)
        os.replace(writer.path, bag_dir / writer.relative_file)
        if src != bag_dir / writer.relative_file and src.exists():
            src.unlink()
        meta = read_metadata(out_dir)
        write_metadata(bag_dir, {"rosbag2_bagfile_information": meta})
    counts = {t.name: t.message_count for t in writer.topics.values()}
    return RecoveryReport(bag_dir, sum(counts.values()), counts, data.complete, data.error,
                          partial_copy)


def needs_recovery(bag_dir: str | os.PathLike) -> bool:
    """Tell whether the folder holds an .mcap file but no metadata.yaml."""
    bag_dir = Path(bag_dir)
    return bool(find_mcap_files(bag_dir)) and not (bag_dir / METADATA_FILE).exists()


def being_written(bag_dir: str | os.PathLike) -> bool:
    """Tell whether a live BagWriter (of any process) holds one of the folder's .mcap files open."""
    for f in find_mcap_files(bag_dir):
        with open(f, "rb") as fh:
            try:
                fcntl.flock(fh.fileno(), fcntl.LOCK_SH | fcntl.LOCK_NB)
            except BlockingIOError:
                return True
    return False


def recover_if_abandoned(bag_dir: str | os.PathLike) -> Optional[RecoveryReport]:
    """Finish a bag whose writer died before closing it (as `ros2 bag reindex` would); None if nothing to do.

    A bag still being written (its writer's lock held) is left alone. The damaged file is
    replaced, not kept beside it (two .mcap-like files in one bag confuse its readers).
    """
    if not needs_recovery(bag_dir) or being_written(bag_dir):
        return None
    return recover_bag(bag_dir, keep_partial=False)


__all__ = [
    "BagWriter", "MessageDefinitionSource", "QosProfile", "TopicInfo", "PartialRead",
    "RecoveryReport", "SEPARATOR", "INFINITE_NS", "parse_msg_dependencies",
    "qos_profiles_yaml", "metadata_dict", "write_metadata", "read_metadata",
    "read_partial", "iter_records_tolerant", "iter_bag_messages", "recover_bag", "needs_recovery",
    "being_written", "recover_if_abandoned",
    "find_mcap_files", "split_type_name",
]
