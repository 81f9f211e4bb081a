#!/usr/bin/python3
"""A stream device for `vfsim live --device stream`: sends the hand's wrench
(version 1 of the format in tools/live/stream.h) and reads back the sensed
wrench and the TCP pose. A haptic device's driver would send what its user
pushes and render the sensed force; this one pushes a slow sine along base y,
with a part across (along x) that a line fixture along y should refuse.

  /usr/bin/python3 examples/live_stream/sender.py --address udp:47500 --seconds 4

Only the standard library. Stops sending after --seconds; vfsim's dead-man
switch then brings the hand's input to zero within 0.2 s.
"""
import argparse
import math
import os
import socket
import sys
import time


def open_socket(address):
    if address.startswith("udp:"):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        return s, ("127.0.0.1", int(address[4:]))
    if address.startswith("unix:"):
        path = address[5:]
        if not path.startswith("/"):
            path = os.path.join(os.environ["XDG_RUNTIME_DIR"], path)
        s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        s.bind("")  # an abstract address of our own, for the replies
        return s, path
    sys.exit("--address: udp:PORT or unix:NAME")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--address", default="udp:47500")
    p.add_argument("--seconds", type=float, default=4.0, help="how long to push")
    p.add_argument("--force", type=float, default=6.0, help="peak force along y, N")
    p.add_argument("--across", type=float, default=0.5, help="the part along x, a fraction of it")
    p.add_argument("--rate", type=float, default=500.0, help="messages per second")
    p.add_argument("--wait", type=float, default=30.0, help="give up if vfsim does not answer within this, s")
    a = p.parse_args()
    sock, to = open_socket(a.address)
    sock.settimeout(0.0)
    # Wait for vfsim to listen and answer: the first messages may go unheard.
    # vfsim answers a message it drops too ("vfsim/1 dropped SEQ REASON"):
    # giving up, say what it answered.
    seq, state, dropped, start = 0, None, None, time.monotonic()
    while state is None:
        if time.monotonic() - start > a.wait:
            sys.exit("vfsim at %s answered only: %s" % (a.address, dropped.strip()) if dropped
                     else "no answer from vfsim at " + a.address)
        seq += 1
        try:
            sock.sendto(("vfsim/1 wrench %d 0 0 0 0 0 0\n" % seq).encode(), to)
            time.sleep(0.05)
            reply = sock.recv(1024).decode()
            if reply.startswith("vfsim/1 state "):
                state = reply
            else:
                dropped = reply
        except (BlockingIOError, ConnectionRefusedError, FileNotFoundError):
            time.sleep(0.05)  # vfsim not listening yet
    t0 = time.monotonic()
    while (t := time.monotonic() - t0) < a.seconds:
        f = a.force * math.sin(2 * math.pi * t / a.seconds)
        seq += 1
        sock.sendto(("vfsim/1 wrench %d %.6f %.6f 0 0 0 0\n" % (seq, a.across * f, f)).encode(), to)
        try:
            while True:
                reply = sock.recv(1024).decode()
                if reply.startswith("vfsim/1 state "):
                    state = reply
                else:
                    dropped = reply
        except BlockingIOError:
            pass
        time.sleep(1.0 / a.rate)
    print(state.strip())


if __name__ == "__main__":
    main()
