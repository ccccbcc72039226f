"""The pipe channel between the twin env and its episode's process."""

from __future__ import annotations

import os
import threading

import numpy as np

from behaviors.episodes.channel import Channel


def test_messages_arrive_whole_and_a_closed_end_reads_none() -> None:
    a_read, b_write = os.pipe()
    b_read, a_write = os.pipe()
    a, b = Channel(a_read, a_write), Channel(b_read, b_write)

    def echo_once_then_close() -> None:
        b.send(b.receive())
        b.close()

    other = threading.Thread(target=echo_once_then_close)
    other.start()
    frame = np.arange(480 * 640 * 3, dtype=np.uint8).reshape(480, 640, 3)  # larger than a pipe
    a.send({"frame": frame, "n": 3})
    echoed = a.receive()
    assert isinstance(echoed, dict) and echoed["n"] == 3
    np.testing.assert_array_equal(echoed["frame"], frame)
    assert a.receive() is None  # the other end has closed
    other.join()
    a.close()
