"""The LCM telemetry of aerowrench-cosim (--lcm file://LOG?mode=w) read back from its log file,
decoded with lcm-gen's Python types of the .lcm files (aerowrench.signals_t,
aerowrench.drone_state_t; fmu/master/README.md). The same types decode live messages of an
lcm.LCM subscriber: signals_t.decode(data)."""

import struct
from collections import namedtuple

import pandas as pd

from .drone_state_t import drone_state_t
from .signals_t import signals_t

SYNC_WORD = 0xEDA1DA01
# Each event: sync word, event number, timestamp [us], channel and data lengths (big-endian).
EVENT_HEADER = struct.Struct(">IqqII")

Event = namedtuple("Event", "number timestamp_us channel data")


def read_events(path):
    """The events of the LCM log at `path`, in order. ValueError names the file: one that does
    not begin with the LCM sync word is not an LCM log; an event cut short or not followed by a
    sync word names its byte offset."""
    with open(path, "rb") as f:
        log = f.read()
    if len(log) < 4 or struct.unpack_from(">I", log)[0] != SYNC_WORD:
        raise ValueError(f"{path} is not an LCM log (it does not begin with 0xEDA1DA01)")
    events, at = [], 0
    while at < len(log):
        if len(log) - at < EVENT_HEADER.size:
            raise ValueError(f"{path}: truncated event header at byte {at}")
        sync, number, timestamp_us, channel_size, data_size = EVENT_HEADER.unpack_from(log, at)
        if sync != SYNC_WORD:
            raise ValueError(f"{path}: no sync word at byte {at}")
        start = at + EVENT_HEADER.size
        end = start + channel_size + data_size
        if end > len(log):
            raise ValueError(f"{path}: the event at byte {at} is cut short")
        channel = log[start : start + channel_size].decode("utf-8", "replace")
        events.append(Event(number, timestamp_us, channel, log[start + channel_size : end]))
        at = end
    return events


def read_signals(path, prefix="AEROWRENCH_"):
    """{component: DataFrame} of the aerowrench.signals_t messages on <prefix><component>
    channels: indexed by sim_time_s [s], one column per signal (the FMU variable names). Events
    on other channels or of another type are left out."""
    rows = {}
    for event in read_events(path):
        if not event.channel.startswith(prefix) or event.data[:8] != fingerprint(signals_t):
            continue
        message = signals_t.decode(event.data)
        rows.setdefault(message.component, []).append(
            (message.sim_time_s, dict(zip(message.name, message.value)))
        )
    return {component: table(samples) for component, samples in rows.items()}


def read_drone_states(path, channel="AEROWRENCH_DRONE_STATE"):
    """The aerowrench.drone_state_t messages on `channel` (aerowrench-cosim --lcm-drone) as a
    DataFrame indexed by sim_time_s [s]: the scalar fields, and the arrays one column per
    element, "p_W[1]" to "p_W[3]" (1-based as the CSV columns), "thrust_N[1]" ..."""
    samples = []
    for event in read_events(path):
        if event.channel != channel:
            continue
        message = drone_state_t.decode(event.data)
        values = {}
        for field in drone_state_t.__slots__:
            if field == "sim_time_s":
                continue
            value = getattr(message, field)
            if isinstance(value, (list, tuple)):
                values.update({f"{field}[{i}]": v for i, v in enumerate(value, start=1)})
            else:
                values[field] = value
        samples.append((message.sim_time_s, values))
    return table(samples)


def fingerprint(message_type):
    """The 8-byte hash an lcm-gen type's encoding begins with."""
    return message_type._get_packed_fingerprint()


def table(samples):
    """[(time, {column: value})] as a DataFrame indexed by sim_time_s."""
    index = pd.Index([t for t, _ in samples], name="sim_time_s")
    return pd.DataFrame([values for _, values in samples], index=index)
