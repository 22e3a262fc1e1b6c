"""The protocol's generated Python messages, found in the build tree.

The build writes protocol/case_pb2.py and protocol/coupling_pb2.py under
build/protocol/python (protocol/CMakeLists.txt, target protocol_python);
AWJ_PROTOCOL_PYTHON names another such folder (a build elsewhere).
"""
import os
import sys

_root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PYTHON_DIR = os.environ.get("AWJ_PROTOCOL_PYTHON", os.path.join(_root, "build", "protocol", "python"))

if not os.path.isfile(os.path.join(PYTHON_DIR, "protocol", "coupling_pb2.py")):
    sys.exit(f"no generated protocol code in {PYTHON_DIR}/protocol: build it with "
             f"scripts/setup.sh (or: cd build && make protocol_python), or set AWJ_PROTOCOL_PYTHON "
             f"to the protocol/python folder of your build")
sys.path.insert(0, PYTHON_DIR)

from protocol import case_pb2, coupling_pb2  # noqa: E402  (needs the path above)

PROTOCOL_VERSION = 1
