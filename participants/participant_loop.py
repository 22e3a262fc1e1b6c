"""The participant side of the coupling protocol (docs/protocol.md): the
DEALER socket and its options, Hello/Welcome, the window loop, Stop/Goodbye
and Error. A model supplies the physics:

    model.start(welcome) -> State at t = 0
    model.advance(advance) -> State at advance.window_end
    model.finish(out_dir, name, ok) -> summary dict (also writes the model's files)
"""
import json
import os
import re
import secrets
import sys
import time

import zmq
from zmq.utils.monitor import recv_monitor_message

from wire import PROTOCOL_VERSION, coupling_pb2 as wire

HEARTBEAT_MS = 1000        # the coupler's default; the case's value never reaches a participant
HEARTBEAT_MISSES = 5
HIGH_WATER_MARK = 100
LINGER_MS = 3000
ADVANCE_TIMEOUT_S = 120.0  # docs/protocol.md, "Timeouts"


class Failure(Exception):
    """The run cannot go on; the text says why. tell: the coupler should hear it as an Error."""

    def __init__(self, text, tell=True):
        super().__init__(text)
        self.tell = tell


class BadInput(Failure):
    """The case or the command line cannot make a model: exit 2."""


class _Channel:
    def __init__(self, endpoint, name):
        self.endpoint = endpoint
        self.ctx = zmq.Context()
        self.sock = self.ctx.socket(zmq.DEALER)
        # A ROUTER silently drops a second connection with a taken id.
        self.sock.setsockopt(zmq.ROUTING_ID, f"{name}#{os.getpid()}-{secrets.token_hex(4)}".encode())
        self.sock.setsockopt(zmq.HEARTBEAT_IVL, HEARTBEAT_MS)
        self.sock.setsockopt(zmq.HEARTBEAT_TIMEOUT, HEARTBEAT_MS * HEARTBEAT_MISSES)
        self.sock.setsockopt(zmq.HEARTBEAT_TTL, HEARTBEAT_MS * HEARTBEAT_MISSES)
        self.sock.setsockopt(zmq.SNDHWM, HIGH_WATER_MARK)
        self.sock.setsockopt(zmq.RCVHWM, HIGH_WATER_MARK)
        self.sock.setsockopt(zmq.LINGER, LINGER_MS)
        self.sock.setsockopt(zmq.IMMEDIATE, 1)  # Hello waits for the coupler, not queued toward nobody
        self.monitor = self.sock.get_monitor_socket(zmq.EVENT_CONNECTED | zmq.EVENT_DISCONNECTED)
        self.connected = False
        self.pending = []
        self.sock.connect(endpoint)

    def send(self, envelope, timeout_s):
        if self.sock.poll(int(timeout_s * 1000), zmq.POLLOUT) == 0:
            raise Failure(f"no coupler at {self.endpoint} accepted a message within {timeout_s:g} s. "
                          f"Is the coupler running there?")
        self.sock.send(envelope.SerializeToString())

    def receive(self, timeout_s):
        deadline = time.monotonic() + timeout_s
        poller = zmq.Poller()
        poller.register(self.sock, zmq.POLLIN)
        poller.register(self.monitor, zmq.POLLIN)
        while True:
            if self.pending:
                return self.pending.pop(0)
            left = deadline - time.monotonic()
            if left <= 0:
                raise Failure(f"the coupler at {self.endpoint} sent nothing for {timeout_s:g} s")
            events = dict(poller.poll(int(left * 1000) + 1))
            if self.sock in events:
                return self._decode(self.sock.recv())
            if self.monitor in events:
                self._check_monitor()

    def _check_monitor(self):
        while self.monitor.poll(0):
            event = recv_monitor_message(self.monitor)["event"]
            if event == zmq.EVENT_CONNECTED:
                self.connected = True
            elif event == zmq.EVENT_DISCONNECTED and self.connected:
                # The coupler's last words (Error or Stop) may still be on their way.
                if self.sock.poll(300, zmq.POLLIN):
                    self.pending.append(self._decode(self.sock.recv()))
                    return
                raise Failure(f"lost the connection to the coupler at {self.endpoint}", tell=False)

    def _decode(self, frame):
        e = wire.Envelope()
        try:
            e.ParseFromString(frame)
        except Exception as error:  # a frame that is no Envelope
            raise Failure(f"the coupler sent a frame that is no Envelope ({error})")
        return e

    def close(self):
        self.sock.disable_monitor()
        self.monitor.close(linger=0)
        self.sock.close()  # lingers up to LINGER_MS to deliver a last Goodbye or Error
        self.ctx.term()


def safe_name(name):
    """A name as a file name: any character but letters, digits, -, _ and . made _."""
    return re.sub(r"[^A-Za-z0-9._-]", "_", name)


def summary_text(summary):
    return json.dumps(summary, indent=2) + "\n"


def write_json(path, data):
    """Written to .tmp and renamed: a killed process leaves only complete files."""
    with open(path + ".tmp", "w") as f:
        f.write(summary_text(data))
    os.replace(path + ".tmp", path)


def run(role, name, endpoint, join_timeout, out_dir, model):
    """The whole protocol; returns the exit code (0 done, 1 failure, 2 endpoint or case refused)."""
    section = {wire.PARTICLES: "particles_case", wire.SURFACE: "surface_case"}[role]
    entries = {wire.PARTICLES: "particles", wire.SURFACE: "surface"}[role]  # the State's part for our role
    os.makedirs(out_dir, exist_ok=True)
    try:
        channel = _Channel(endpoint, name)
    except zmq.ZMQError as error:
        print(f"{name}: --connect {endpoint}: ZeroMQ refuses it ({error}): give tcp://HOST:PORT or ipc://PATH",
              file=sys.stderr)
        return 2
    started = False
    try:
        hello = wire.Envelope()
        hello.hello.protocol_version = PROTOCOL_VERSION
        hello.hello.role = role
        hello.hello.name = name
        channel.send(hello, join_timeout)
        e = channel.receive(join_timeout)
        if e.WhichOneof("body") == "error":
            raise Failure(f"the coupler refused us: {e.error.origin}: {e.error.reason}", tell=False)
        if e.WhichOneof("body") != "welcome":
            raise Failure(f"expected Welcome after Hello, got {e.WhichOneof('body')}")
        welcome = e.welcome
        if welcome.protocol_version != PROTOCOL_VERSION:
            raise Failure(f"the coupler speaks protocol version {welcome.protocol_version}, we speak "
                          f"{PROTOCOL_VERSION}")
        if welcome.WhichOneof("section") != section:
            raise Failure(f"the Welcome carries {welcome.WhichOneof('section')}, expected {section}")
        print(f"{name}: joined {endpoint}, case '{welcome.case_title}', end time {welcome.end_time:g} s",
              file=sys.stderr)
        started = True
        out = wire.Envelope()
        out.state.CopyFrom(model.start(welcome))
        channel.send(out, ADVANCE_TIMEOUT_S)
        while True:
            e = channel.receive(ADVANCE_TIMEOUT_S)
            kind = e.WhichOneof("body")
            if kind == "advance":
                # One force per entry of our last State, in its order (docs/protocol.md, "Roles").
                sent = len(getattr(out.state, entries).position) // 3
                if len(e.advance.force) != 3 * sent:
                    raise Failure(f"Advance {e.advance.window} has {len(e.advance.force)} force values, expected "
                                  f"{3 * sent} (3 per entry of our last State)")
                t0 = time.monotonic()
                state = model.advance(e.advance)
                state.compute_seconds = time.monotonic() - t0
                out = wire.Envelope()
                out.state.CopyFrom(state)
                channel.send(out, ADVANCE_TIMEOUT_S)
            elif kind == "stop":
                summary = model.finish(out_dir, name, True)
                write_json(os.path.join(out_dir, f"{safe_name(name)}_summary.json"), summary)
                bye = wire.Envelope()
                bye.goodbye.summary_json = summary_text(summary)  # the coupler keeps the same text
                channel.send(bye, ADVANCE_TIMEOUT_S)
                channel.close()
                print(f"{name}: stopped ({e.stop.reason}); output in {out_dir}", file=sys.stderr)
                return 0
            elif kind == "error":
                raise Failure(f"the run was ended by {e.error.origin}: {e.error.reason}", tell=False)
            else:
                raise Failure(f"unexpected {kind} from the coupler during the run")
    except Exception as error:  # Failure, or our own model's: tell the coupler, keep what we have
        reason = str(error) if isinstance(error, Failure) else f"{type(error).__name__}: {error}"
        print(f"{name}: error: {reason}", file=sys.stderr)
        if getattr(error, "tell", True):  # not when the coupler ended the run or is gone
            try:
                bye = wire.Envelope()
                bye.error.origin = name
                bye.error.reason = reason
                channel.send(bye, 1.0)
            except Exception:
                pass  # the coupler is gone; nothing to tell
        if started:
            try:
                write_json(os.path.join(out_dir, f"{safe_name(name)}_summary.json"), model.finish(out_dir, name, False))
            except Exception:
                pass
        channel.close()
        return 2 if isinstance(error, BadInput) else 1
