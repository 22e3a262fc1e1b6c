"""The command line every Python participant shares with the C++ solvers:
--connect ENDPOINT, --out DIR, --name NAME, --join-timeout S; --help exits 0,
a bad argument exits 2 with what is wrong and how to fix it."""
import argparse
import re
import sys

# docs/protocol.md, "Transport": tcp://HOST:PORT with PORT 1..65535, or ipc://PATH.
_TCP = re.compile(r"^tcp://([^:/\s]+|\[[0-9a-fA-F:.]+\]):([0-9]{1,5})$")
_IPC = re.compile(r"^ipc://\S+$")


def endpoint_problem(endpoint):
    """None for a well-formed endpoint, else what is wrong with it."""
    m = _TCP.match(endpoint)
    if m:
        port = int(m.group(2))
        return None if 1 <= port <= 65535 else f"port {port} is not in 1..65535"
    if _IPC.match(endpoint):
        return None
    return "expected tcp://HOST:PORT (PORT 1..65535) or ipc://PATH"


class Parser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write(f"{self.prog}: {message}\nusage: {self.format_usage()[7:]}"
                         f"(--help lists every option)\n")
        sys.exit(2)


def parser(prog, description, default_name):
    p = Parser(prog=prog, description=description)
    p.add_argument("--connect", metavar="ENDPOINT", required=True,
                   help="the coupler's endpoint, e.g. tcp://127.0.0.1:5555")
    p.add_argument("--out", metavar="DIR", default=".",
                   help="output folder (summary, history); default .")
    p.add_argument("--name", metavar="NAME", default=default_name,
                   help=f"the participant's name in Hello, unique in the run; default {default_name}")
    p.add_argument("--join-timeout", metavar="S", type=float, default=30.0,
                   help="seconds to wait for the coupler's answer to Hello, in [1, 86400]; default 30")
    return p


def check_common(p, args):
    """The checks argparse cannot express; exits 2 naming the argument."""
    problem = endpoint_problem(args.connect)
    if problem:
        p.error(f"--connect {args.connect}: {problem}")
    if not 1 <= args.join_timeout <= 86400:
        p.error(f"--join-timeout {args.join_timeout:g}: must be in [1, 86400] seconds")
    if not args.name or len(args.name) > 200 or not args.name.isprintable():
        p.error(f"--name {args.name!r}: give 1 to 200 printable characters")
