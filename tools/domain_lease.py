#!/usr/bin/env python3
"""Run a command on a ROS_DOMAIN_ID of its own, leased with domain_coordinator.

Parallel test runs on one machine must not meet over DDS. domain_coordinator (ROS 2's
ament_cmake_ros uses it for isolated tests) reserves a domain id by binding the local TCP
port 32768 + id for as long as the lease lasts; the kernel frees the port when the holder
exits, however it exits, so no stale lock is left behind. Every program that leases through
domain_coordinator (this one, ament_cmake_ros's isolated tests, `ros2 test`) therefore avoids
the others' ids, and the ports live in the same network namespace as the DDS traffic they
keep apart.

The ids are 20..99: domain_coordinator alone would hand out 1..100 from 1 up, where people
keep the domains they use by hand; 0 is ROS's default. Ids above 101 are not safe on Linux
(their DDS ports collide with the ephemeral port range).

A ROS_DOMAIN_ID set by the caller is used as given, unleased: the caller chose it. Unless set,
ROS_AUTOMATIC_DISCOVERY_RANGE is LOCALHOST, so that DDS stays on this host.

Examples:
    ./tplatform exec python tools/domain_lease.py -- python tools/soak.py --duration 60
    ./tplatform exec python tools/domain_lease.py -- env | grep ROS_
"""
from __future__ import annotations

import argparse
import contextlib
import os
import subprocess
import sys
from collections.abc import Iterator, Mapping, Sequence

import domain_coordinator

TEST_DOMAINS = range(20, 100)   # clear of ROS's default 0 and of the low ids people pick


class NoFreeDomain(RuntimeError):
    """Every id of the range is leased by someone else on this machine."""


class RangeSelector:
    """domain_coordinator selector: the ids of ``ids`` in turn, from the first.

    domain_coordinator calls it once per attempt (at most 100 attempts) and tries to bind
    the port of the id it returns.
    """

    def __init__(self, ids: Sequence[int]) -> None:
        if not ids:
            raise ValueError('empty domain id range')
        self._ids = ids
        self._next = 0

    def __call__(self) -> int:
        domain = self._ids[self._next % len(self._ids)]
        self._next += 1
        return domain


@contextlib.contextmanager
def leased_domain(ids: Sequence[int] = TEST_DOMAINS) -> Iterator[int]:
    """A ROS domain id of ``ids`` that no other domain_coordinator user holds while inside.

    Raises NoFreeDomain when every id is held.
    """
    lease = domain_coordinator.domain_id(selector=RangeSelector(ids))
    try:
        domain = lease.__enter__()
    except RuntimeError as exc:   # domain_coordinator's 'Failed to get a unique ROS domain ID'
        raise NoFreeDomain(
            f'every ROS_DOMAIN_ID in {ids[0]}..{ids[-1]} is leased by another run on this '
            f'machine (domain_coordinator ports {domain_coordinator.impl.PORT_BASE + ids[0]}..'
            f'{domain_coordinator.impl.PORT_BASE + ids[-1]} are bound); wait for one to end, '
            'or set ROS_DOMAIN_ID yourself') from exc
    try:
        yield domain
    finally:
        # Released as after a normal end whatever ended the block: domain_coordinator yields
        # inside a try that takes an OSError for a busy port and tries the next id, so an
        # OSError of the block thrown into it would come back as "generator didn't stop".
        lease.__exit__(None, None, None)


@contextlib.contextmanager
def ros_environment(env: Mapping[str, str] | None = None,
                    ids: Sequence[int] = TEST_DOMAINS) -> Iterator[dict[str, str]]:
    """A copy of ``env`` (default os.environ) with ROS_DOMAIN_ID (leased unless given) and
    ROS_AUTOMATIC_DISCOVERY_RANGE (LOCALHOST unless given) set."""
    out = dict(os.environ if env is None else env)
    out.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    if 'ROS_DOMAIN_ID' in out:
        yield out
        return
    with leased_domain(ids) as domain:
        out['ROS_DOMAIN_ID'] = str(domain)
        yield out


def describe(env: Mapping[str, str], leased: bool) -> str:
    how = 'leased with domain_coordinator' if leased else 'given by the caller'
    return (f'ROS_DOMAIN_ID={env["ROS_DOMAIN_ID"]} ({how}), '
            f'ROS_AUTOMATIC_DISCOVERY_RANGE={env["ROS_AUTOMATIC_DISCOVERY_RANGE"]}')


def run(command: Sequence[str], *, label: str = 'domain_lease',
        ids: Sequence[int] = TEST_DOMAINS) -> int:
    """Run ``command`` in the leased environment, holding the lease until it exits; its exit
    code (130 on Ctrl-C, 2 when no id is free, 127 when it cannot start)."""
    leased = 'ROS_DOMAIN_ID' not in os.environ
    try:
        with ros_environment(ids=ids) as env:
            print(f'[{label}] {describe(env, leased)}', file=sys.stderr, flush=True)
            try:
                proc = subprocess.Popen(list(command), env=env)
            except OSError as exc:
                print(f'[{label}] cannot start {command[0]}: {exc}', file=sys.stderr)
                return 127
            return wait_for(proc)
    except NoFreeDomain as exc:
        print(f'[{label}] {exc}', file=sys.stderr)
        return 2


def wait_for(proc: subprocess.Popen) -> int:
    """The child's exit code. Ctrl-C reaches the child too (same process group): let it end
    on its own terms (pytest stops its nodes) rather than kill it; a second Ctrl-C kills it."""
    try:
        return proc.wait()
    except KeyboardInterrupt:
        try:
            proc.wait()
        except KeyboardInterrupt:
            proc.kill()
            proc.wait()
        return 130


def parse_range(text: str) -> range:
    first, sep, last = text.partition('..')
    try:
        ids = range(int(first), int(last if sep else first) + 1)
    except ValueError:
        raise argparse.ArgumentTypeError(f'not a range FIRST..LAST: {text!r}') from None
    if not ids or ids[0] < 0 or ids[-1] > 232:
        raise argparse.ArgumentTypeError(f'domain ids are 0..232, in order: {text!r}')
    return ids


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog='domain_lease', description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog='\n\n'.join(__doc__.split('\n\n')[1:]))
    ap.add_argument('--ids', type=parse_range, default=TEST_DOMAINS, metavar='FIRST..LAST',
                    help=f'the ids to lease from (default {TEST_DOMAINS[0]}..{TEST_DOMAINS[-1]})')
    ap.add_argument('--label', default='domain_lease', help='prefix of the line naming the id')
    ap.add_argument('command', nargs=argparse.REMAINDER, help='the command (after --)')
    args = ap.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ['--'] else args.command
    if not command:
        ap.error('give a command, e.g. domain_lease.py -- python -m pytest test/workspace')
    return run(command, label=args.label, ids=args.ids)


if __name__ == '__main__':
    sys.exit(main())
