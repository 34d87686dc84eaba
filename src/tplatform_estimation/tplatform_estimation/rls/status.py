"""Input faults and estimate status of the capacitance estimator (for /diagnostics).

No rclpy here.
"""
from __future__ import annotations

import enum


class InputFault(enum.IntFlag):
    """What was wrong with one ElectricalSamples block, and how it was handled."""

    NONE = 0
    #: A NaN, infinite or absurd (|v| > 1e7 V, |i| > 1e3 A) sample: skipped, the sample
    #: pair (k-1, k) of (18) restarts at the next good sample.
    INVALID_SAMPLE = enum.auto()
    #: voltage/current arrays of different lengths: block rejected (which sample is which
    #: is unknown); the next block then shows a gap.
    UNEQUAL_LENGTHS = enum.auto()
    #: Equal arrays, but not ``block_length`` samples: processed, reported.
    BLOCK_LENGTH_MISMATCH = enum.auto()
    #: No samples: nothing to do.
    EMPTY_BLOCK = enum.auto()
    #: first_sequence beyond the expected one: samples lost; the regression restarts from
    #: the block's first sample pair, the excitation monitor refills first.
    SEQUENCE_GAP = enum.auto()
    #: first_sequence equal to the previous block's: block rejected.
    DUPLICATE_BLOCK = enum.auto()
    #: first_sequence older than expected (reordered or late): block rejected, or only its
    #: new tail processed when it overlaps the stream.
    REORDERED_BLOCK = enum.auto()
    #: The stream restarted (first_sequence 0 again, or resync_after_blocks old blocks in a
    #: row): followed from here, regression restarted, estimate kept.
    SEQUENCE_RESET = enum.auto()
    #: The stamp disagrees with the previous stamp + (sequence difference) * T_s by more
    #: than clock_jump_tolerance: time base re-anchored to this block; estimates unaffected.
    CLOCK_JUMP = enum.auto()
    #: sample_period not a positive finite number: block rejected.
    BAD_SAMPLE_PERIOD = enum.auto()
    #: sample_period off the configured one by more than the tolerance: block rejected
    #: ((19), the prewarping and the excitation window assume the configured rate).
    SAMPLE_PERIOD_MISMATCH = enum.auto()

    def describe(self) -> list[str]:
        """Names of the set flags, lower case ('sequence_gap', ...)."""
        return [f.name.lower() for f in InputFault if f and f in self and f.name]


#: Faults after which the block is not processed at all.
REJECTING_FAULTS = (InputFault.UNEQUAL_LENGTHS | InputFault.EMPTY_BLOCK
                    | InputFault.DUPLICATE_BLOCK | InputFault.BAD_SAMPLE_PERIOD
                    | InputFault.SAMPLE_PERIOD_MISMATCH)


class ChannelStatus(enum.IntFlag):
    """Why an actuator's estimate is (in)valid at the end of a block; NONE means valid.

    The values are fixed: the compiled kernel writes them (``kernels.ST_*``)."""

    NONE = 0
    #: Excitation below threshold (voltage or current): theta and P held, not updated.
    NO_EXCITATION = 1
    #: Fewer than settle_samples updates since reset, hold or fault.
    SETTLING = 2
    #: C or R outside capacitance_range / resistance_range, or theta_2 <= 0.
    OUT_OF_RANGE = 4
    #: The block had no usable sample for this actuator (rejected block, all invalid).
    NO_DATA = 8
    #: The covariance bound or floor acted during the block (informational).
    COVARIANCE_BOUNDED = 16
    #: An update was refused as numerically unusable (informational).
    NUMERIC = 32

    def describe(self) -> list[str]:
        return [f.name.lower() for f in ChannelStatus if f and f in self and f.name]


#: Informational status bits that do not make an estimate invalid.
INFORMATIONAL_STATUS = ChannelStatus.COVARIANCE_BOUNDED | ChannelStatus.NUMERIC
