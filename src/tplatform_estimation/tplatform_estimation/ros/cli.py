"""Small helpers shared by node entry points."""
from __future__ import annotations

import sys


def print_help_if_asked(doc: str, argv: list[str] | None = None) -> bool:
    """Nodes take ROS arguments only; ``--help`` before ``--ros-args`` prints the node's doc."""
    args = sys.argv[1:] if argv is None else argv
    own = args[:args.index('--ros-args')] if '--ros-args' in args else args
    if '-h' in own or '--help' in own:
        print(doc.strip())
        print('\nParameters are ROS parameters: --ros-args --params-file FILE, or -p name:=value.')
        return True
    return False
