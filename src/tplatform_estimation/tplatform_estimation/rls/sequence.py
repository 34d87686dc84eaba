"""Sequence tracking of the electrical sample stream: where a block sits in the stream.

Every ElectricalSamples block states the sequence index of its first sample and the stamp
of that sample. :class:`SequenceTracker` compares a block with the stream followed so far
and returns a :class:`SequenceDecision`: continue, a gap of N lost samples, a restart of
the stream (sequence back at 0, or many old blocks in a row: a driver restart), a block
that overlaps the stream (its new tail is used), a duplicate or an out-of-order block
(rejected). The regression (18) is restarted where the samples are not continuous.
No rclpy, no numpy.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass

from tplatform_estimation.rls.status import InputFault


class SequenceAction(enum.Enum):
    """Where a block sits in the stream."""

    FIRST = 'first'                # first block after a reset: followed from here
    CONTINUE = 'continue'          # starts where the stream left off
    GAP = 'gap'                    # starts later: samples lost, regression restarted
    RESET = 'reset'                # sequence back at 0: stream followed again, restarted
    RESYNC = 'resync'              # resync_after_blocks old blocks in a row: taken as a restart
    OVERLAP = 'overlap'            # starts inside the stream, ends past it: the new tail is used
    DUPLICATE = 'duplicate'        # same first sequence as the last accepted block: rejected
    OUT_OF_ORDER = 'out_of_order'  # older than the stream: rejected


_FAULT = {
    SequenceAction.FIRST: 0,
    SequenceAction.CONTINUE: 0,
    SequenceAction.GAP: int(InputFault.SEQUENCE_GAP),
    SequenceAction.RESET: int(InputFault.SEQUENCE_RESET),
    SequenceAction.RESYNC: int(InputFault.SEQUENCE_RESET),
    SequenceAction.OVERLAP: int(InputFault.REORDERED_BLOCK),
    SequenceAction.DUPLICATE: int(InputFault.DUPLICATE_BLOCK),
    SequenceAction.OUT_OF_ORDER: int(InputFault.REORDERED_BLOCK),
}
_RESTARTS = frozenset((SequenceAction.GAP, SequenceAction.RESET, SequenceAction.RESYNC))
_REJECTS = frozenset((SequenceAction.DUPLICATE, SequenceAction.OUT_OF_ORDER))


@dataclass(frozen=True, slots=True)
class SequenceDecision:
    """What to do with one block."""

    action: SequenceAction
    lost: int = 0        # samples missing before the block (GAP) [samples]
    skip: int = 0        # leading samples already processed (OVERLAP) [samples]
    message: str = ''    # human-readable description for /diagnostics ('' when nothing to say)

    @property
    def accepted(self) -> bool:
        """The block (from sample ``skip`` on) goes into the regression."""
        return self.action not in _REJECTS

    @property
    def restart(self) -> bool:
        """The samples are not continuous with the last accepted block: restart the regression."""
        return self.action in _RESTARTS

    @property
    def fault(self) -> int:
        """InputFault bits of this decision, as a plain int (0: none)."""
        return _FAULT[self.action]


@dataclass(frozen=True, slots=True)
class ClockJump:
    """A block's stamp disagrees with the previous accepted block advanced by sequence * T_s."""

    jump: float          # stamp minus expected stamp [s]
    message: str

    fault = int(InputFault.CLOCK_JUMP)


# The common cases allocate nothing (the tracker runs once per 1 kHz block).
_FIRST = SequenceDecision(SequenceAction.FIRST)
_CONTINUE = SequenceDecision(SequenceAction.CONTINUE)


class SequenceTracker:
    """Follows the first-sample sequence indices and stamps of the accepted blocks.

    Call :meth:`decide` for every block that passed the other input checks, then, if the
    decision is accepted and the block was processed, :meth:`clock_jump` (optional) and
    :meth:`commit`.
    """

    def __init__(self, resync_after_blocks: int, clock_jump_tolerance: float) -> None:
        self.resync_after_blocks = resync_after_blocks    # old blocks in a row taken as a restart
        self.clock_jump_tolerance = clock_jump_tolerance  # [s]
        self.reset()

    def reset(self) -> None:
        """Forget the stream: the next block is FIRST."""
        self.expected: int | None = None   # sequence index the next block should start at
        self.last_first = 0                # first sequence of the last accepted block
        self.last_stamp_ns = 0             # stamp of that block's first sample [ns]
        self.last_sequence = -1            # sequence index of the last sample that went in
        self.last_out_stamp_ns = 0         # stamp of that sample [ns]
        self.old_run = 0                   # blocks in a row older than the stream

    def decide(self, first_sequence: int, n: int) -> SequenceDecision:
        """Where a block of ``n`` samples starting at ``first_sequence`` sits in the stream.

        Counts old blocks towards a resync; the stream position itself moves only with
        :meth:`commit`."""
        expected = self.expected
        if expected is None:
            return _FIRST
        if first_sequence == expected:
            self.old_run = 0
            return _CONTINUE
        if first_sequence > expected:
            self.old_run = 0
            lost = first_sequence - expected
            return SequenceDecision(
                SequenceAction.GAP, lost=lost,
                message=f'sequence gap: expected {expected}, got {first_sequence} '
                        f'({lost} samples lost): regression restarted')
        # first_sequence < expected: a restarted stream, an overlap, or an old block.
        if first_sequence == 0 and self.last_first > 0:
            self.old_run = 0
            return SequenceDecision(
                SequenceAction.RESET,
                message=f'sequence restarted at 0 (was at {expected}): '
                        'stream followed again, regression restarted')
        if first_sequence + n > expected and first_sequence > self.last_first:
            self.old_run = 0
            skip = expected - first_sequence
            return SequenceDecision(
                SequenceAction.OVERLAP, skip=skip,
                message=f'block overlaps the stream (first_sequence {first_sequence}, '
                        f'expected {expected}): first {skip} samples skipped')
        self.old_run += 1
        if self.old_run >= self.resync_after_blocks:
            run, self.old_run = self.old_run, 0
            return SequenceDecision(
                SequenceAction.RESYNC,
                message=f'{run} blocks in a row older than the stream (now {first_sequence}, '
                        f'expected {expected}): taken as a stream restart, regression restarted')
        if first_sequence == self.last_first:
            return SequenceDecision(
                SequenceAction.DUPLICATE,
                message=f'duplicate block (first_sequence {first_sequence}): rejected')
        return SequenceDecision(
            SequenceAction.OUT_OF_ORDER,
            message=f'out-of-order block (first_sequence {first_sequence}, expected {expected}): '
                    'rejected')

    def clock_jump(self, decision: SequenceDecision, first_sequence: int, stamp_ns: int,
                   sample_period: float) -> ClockJump | None:
        """The clock check of an accepted block against the previous accepted one: its stamp
        [ns] against that block's stamp advanced by (sequence difference) * T_s [s]. None
        when within clock_jump_tolerance, or after a restart (no previous block to compare)."""
        if decision.action is SequenceAction.FIRST or decision.action in _RESTARTS:
            return None
        expected_stamp = self.last_stamp_ns + round(
            (first_sequence - self.last_first) * sample_period * 1e9)
        jump = (stamp_ns - expected_stamp) * 1e-9
        if abs(jump) <= self.clock_jump_tolerance:
            return None
        return ClockJump(jump, f'clock jump of {jump * 1e3:+.3f} ms against sequence * T_s: '
                               'time base re-anchored (estimates unaffected)')

    def commit(self, first_sequence: int, n: int, stamp_ns: int, sample_period: float) -> None:
        """The block of ``n`` samples starting at ``first_sequence``, stamped ``stamp_ns`` [ns]
        with period ``sample_period`` [s], went in: the stream continues after it."""
        self.expected = first_sequence + n
        self.last_first = first_sequence
        self.last_stamp_ns = stamp_ns
        self.last_sequence = first_sequence + n - 1
        self.last_out_stamp_ns = stamp_ns + round((n - 1) * sample_period * 1e9)
