"""Fuzzing the shim frame decoder and message parsers with hypothesis: well over 10^5 inputs
in total (batches of inputs per example, counted below), in well under a minute.

Properties: arbitrary bytes never raise and anything returned passed the CRC; valid frames
survive any chunking; a damaged frame never stops the next good one from being decoded; the
message parsers fail only with ProtocolError; the stand-in board answers any payload without
raising.
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hilbench.devices.protocol import shim as sp
from hilbench.devices.protocol.frame import (MAX_PAYLOAD, MIN_PAYLOAD, FrameDecoder, cobs_encode, crc16_ccitt, decode_frame,
                                     encode_frame)

FAST = dict(deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])


def test_crc_and_cobs_reference_vectors():
    assert crc16_ccitt(b"123456789") == 0x29B1              # CRC-16/CCITT-FALSE check value
    assert cobs_encode(b"\x11\x22\x00\x33") == b"\x03\x11\x22\x02\x33"   # Wikipedia's COBS examples
    assert cobs_encode(b"\x00\x00") == b"\x01\x01\x01"
    assert cobs_encode(bytes(range(1, 255))) == b"\xff" + bytes(range(1, 255)) + b"\x01"
    assert decode_frame(encode_frame(b"\x02\x01\x00")[:-1]) == b"\x02\x01\x00"
    # The worked example of docs/reference/protocol.md section 2.
    assert encode_frame(sp.pack_hello(0)) == bytes.fromhex("02 01 01 02 01 03 6C 88 00")


def _chunks(data: bytes, cuts: list[int]) -> list[bytes]:
    points = sorted({c % (len(data) + 1) for c in cuts})
    out, last = [], 0
    for p in points:
        out.append(data[last:p])
        last = p
    out.append(data[last:])
    return out


# Each example feeds a batch of inputs (hypothesis' per-example overhead is ~1 ms here); the
# totals: 2500*20 + 1500*10 + 1500*20 + 1000*20 + 500 = 115 500 decoder/parser inputs.


@pytest.mark.slow
@settings(max_examples=2_500, **FAST)
@given(st.lists(st.binary(max_size=300), min_size=20, max_size=20), st.lists(st.integers(0, 10_000), max_size=4))
def test_arbitrary_bytes_never_raise_and_only_crc_valid_payloads_come_out(batch, cuts):
    for data in batch:
        decoder = FrameDecoder()
        out = [p for chunk in _chunks(data, cuts) for p in decoder.feed(chunk)]
        assert decoder.frames == len(out)
        for payload in out:
            assert MIN_PAYLOAD <= len(payload) <= MAX_PAYLOAD
            assert decode_frame(encode_frame(payload)[:-1]) == payload


@settings(max_examples=1_500, **FAST)
@given(st.lists(st.binary(min_size=MIN_PAYLOAD, max_size=MAX_PAYLOAD), min_size=1, max_size=4),
       st.lists(st.lists(st.integers(0, 10_000), max_size=6), min_size=10, max_size=10), st.integers(0, 3))
@pytest.mark.slow
def test_valid_frames_survive_any_chunking_and_idle_delimiters(payloads, chunkings, idle):
    wire = b"\x00" * idle + b"".join(encode_frame(p) + b"\x00" * idle for p in payloads)
    for cuts in chunkings:
        decoder = FrameDecoder()
        out = [p for chunk in _chunks(wire, cuts) for p in decoder.feed(chunk)]
        assert out == payloads and decoder.corrupt == 0


@settings(max_examples=1_500, **FAST)
@given(st.binary(min_size=MIN_PAYLOAD, max_size=64), st.binary(min_size=MIN_PAYLOAD, max_size=64),
       st.lists(st.lists(st.tuples(st.integers(0, 10_000), st.integers(1, 255)), min_size=1, max_size=3),
                min_size=20, max_size=20),
       st.booleans())
@pytest.mark.slow
def test_damage_is_dropped_and_the_next_frame_still_decodes(bad, good, damages, truncate):
    clean, tail = encode_frame(bad), encode_frame(good)
    for flips in damages:
        wire = bytearray(clean)
        for pos, mask in flips:
            i = pos % (len(wire) - 1)    # keep the delimiter: damage inside the frame
            wire[i] ^= mask
        if truncate:
            wire = wire[: len(wire) // 2] + b"\x00"
        decoder = FrameDecoder()
        out = decoder.feed(bytes(wire) + tail)
        assert out and out[-1] == good
        assert decoder.frames + decoder.corrupt >= 2


@settings(max_examples=1_000, **FAST)
@given(st.lists(st.binary(max_size=80), min_size=20, max_size=20))
def test_message_parsers_fail_only_with_protocol_error(batch):
    for payload in batch:
        for parse in (sp.head, sp.unpack_hello, sp.unpack_hello_reply, sp.unpack_tick, sp.unpack_tick_reply,
                      sp.unpack_error):
            try:
                parse(payload)
            except sp.ProtocolError:
                pass


@pytest.fixture(scope="module")
def standin():
    from hilbench.config import load_config
    from hilbench.twins.shim import ShimStandIn
    from tests.support.transport_rigs import CONTROLLER

    board = ShimStandIn(load_config(), CONTROLLER)
    board.handle(sp.pack_hello(0), 0)
    yield board
    board.board.close()


@settings(max_examples=500, **FAST)
@given(st.sampled_from([sp.HELLO, sp.TICK, sp.CONSOLE, sp.SAFE, 0x7E]), st.integers(0, 0xFFFF),
       st.binary(max_size=40))
def test_standin_answers_any_payload(standin, kind, seq, body):
    payload = bytes((kind, seq & 0xFF, seq >> 8)) + body
    for reply in standin.handle(payload, 0):
        kind_out, seq_out = sp.head(reply)
        assert seq_out == seq and kind_out in (kind | sp.REPLY, sp.ERROR)
        assert len(encode_frame(reply)) <= 2 * MAX_PAYLOAD


def test_a_payload_shorter_than_the_header_is_a_corrupt_frame():
    """docs/reference/protocol.md 2: payloads are 3..250 bytes; a good CRC over 1 or 2 bytes is still no message,
    so the receiver counts it as corrupt (the shim then reports RX_CORRUPT) instead of dropping it silently."""
    for short in (b"\x02", b"\x02\x01"):
        decoder = FrameDecoder()
        assert decoder.feed(encode_frame(short)) == [] and decoder.corrupt == 1
