"""SequenceTracker (rls/sequence.py): each decision on its own, without the estimator."""
from __future__ import annotations

import pytest

from tplatform_estimation.rls.sequence import SequenceAction, SequenceTracker
from tplatform_estimation.rls.status import InputFault

N = 10          # samples per block
TS = 1e-4       # sample period [s]
RESYNC = 3      # old blocks in a row taken as a restart


def following(first_sequence: int = 0) -> SequenceTracker:
    """A tracker that has accepted one block at ``first_sequence`` (stamp = sequence * T_s)."""
    tracker = SequenceTracker(resync_after_blocks=RESYNC, clock_jump_tolerance=1e-3)
    assert tracker.decide(first_sequence, N).action is SequenceAction.FIRST
    tracker.commit(first_sequence, N, round(first_sequence * TS * 1e9), TS)
    return tracker


def test_first_block_is_accepted_without_fault():
    tracker = SequenceTracker(RESYNC, 1e-3)
    d = tracker.decide(1234, N)
    assert d.action is SequenceAction.FIRST and d.accepted and not d.restart
    assert d.fault == 0 and d.message == '' and d.lost == 0 and d.skip == 0
    assert tracker.clock_jump(d, 1234, 5, TS) is None        # nothing to compare with


def test_continuing_block_is_accepted_and_commit_moves_the_stream():
    tracker = following(100)
    d = tracker.decide(110, N)
    assert d.action is SequenceAction.CONTINUE and d.accepted and d.fault == 0
    tracker.commit(110, N, 11_000_000, TS)
    assert tracker.expected == 120 and tracker.last_sequence == 119
    assert tracker.last_out_stamp_ns == 11_000_000 + round((N - 1) * TS * 1e9)


def test_gap_reports_the_lost_samples_and_restarts():
    d = following(0).decide(35, N)
    assert d.action is SequenceAction.GAP and d.accepted and d.restart
    assert d.lost == 25 and d.fault == int(InputFault.SEQUENCE_GAP)
    assert '25 samples lost' in d.message


def test_sequence_back_at_zero_is_a_stream_restart():
    d = following(500).decide(0, N)
    assert d.action is SequenceAction.RESET and d.accepted and d.restart
    assert d.fault == int(InputFault.SEQUENCE_RESET) and 'restarted at 0' in d.message


def test_overlapping_block_skips_the_samples_already_processed():
    d = following(100).decide(104, N)
    assert d.action is SequenceAction.OVERLAP and d.accepted and not d.restart
    assert d.skip == 6 and d.fault == int(InputFault.REORDERED_BLOCK)


def test_duplicate_block_is_rejected():
    d = following(100).decide(100, N)
    assert d.action is SequenceAction.DUPLICATE and not d.accepted
    assert d.fault == int(InputFault.DUPLICATE_BLOCK) and 'duplicate' in d.message


def test_old_block_is_rejected_as_out_of_order():
    tracker = following(100)
    tracker.commit(110, N, 11_000_000, TS)
    d = tracker.decide(90, N)
    assert d.action is SequenceAction.OUT_OF_ORDER and not d.accepted
    assert d.fault == int(InputFault.REORDERED_BLOCK) and tracker.old_run == 1


def test_many_old_blocks_in_a_row_resync_the_stream():
    tracker = following(1000)
    actions = [tracker.decide(10 + k * N, N).action for k in range(RESYNC)]
    assert actions == [SequenceAction.OUT_OF_ORDER] * (RESYNC - 1) + [SequenceAction.RESYNC]
    assert tracker.old_run == 0
    d = SequenceTracker(1, 1e-3)
    d.decide(1000, N)
    d.commit(1000, N, 0, TS)
    resync = d.decide(10, N)
    assert resync.accepted and resync.restart and resync.fault == int(InputFault.SEQUENCE_RESET)
    assert '1 blocks in a row older' in resync.message


def test_an_accepted_block_ends_the_old_run():
    tracker = following(1000)
    tracker.decide(10, N)
    assert tracker.old_run == 1
    tracker.decide(1010, N)
    assert tracker.old_run == 0


@pytest.mark.parametrize('offset_ns, jumps', [(0, False), (999_000, False), (1_500_000, True),
                                              (-2_000_000, True)])
def test_clock_jump_against_sequence_times_period(offset_ns, jumps):
    tracker = following(0)
    d = tracker.decide(N, N)
    jump = tracker.clock_jump(d, N, round(N * TS * 1e9) + offset_ns, TS)
    assert (jump is not None) == jumps
    if jumps:
        assert jump.jump == pytest.approx(offset_ns * 1e-9)
        assert jump.fault == int(InputFault.CLOCK_JUMP) and 'clock jump' in jump.message


def test_no_clock_check_across_a_restart():
    tracker = following(0)
    d = tracker.decide(10_000, N)                 # gap: the stamps are not comparable
    assert tracker.clock_jump(d, 10_000, 0, TS) is None


def test_reset_forgets_the_stream():
    tracker = following(100)
    tracker.reset()
    assert tracker.decide(100, N).action is SequenceAction.FIRST
    assert tracker.last_sequence == -1
