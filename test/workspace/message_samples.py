"""One instance of every custom message, with values that only an exact round trip keeps:
non-representable decimals, extreme magnitudes, the full uint64 range, arrays of
unequal content, non-ASCII text. Shared by the DDS and the bag round-trip tests."""
from __future__ import annotations

import math

STAMP = (1_765_000_000, 123_456_789)
SAMPLES = [0.1, -2.5e3, 1e-12, 2900.000000001, -0.0, 1.7976931348623157e308, 5e-324, math.pi, 3.0, 7.25]


def values() -> dict[str, dict]:
    """Field values per message type (arrays as lists of floats)."""
    return {
        'ElectricalSamples': dict(
            sample_period=1e-4, first_sequence=2**64 - 11,
            voltage_1=SAMPLES, current_1=[s * 1e-9 for s in SAMPLES],
            voltage_2=list(reversed(SAMPLES)), current_2=[-s for s in SAMPLES]),
        'ActuatorState': dict(
            last_sequence=123456789012, capacitance=[1.0123e-9, 0.987654321e-9],
            resistance=[12345.678, 23456.789], length=[0.037884, 0.039264],
            drive_voltage=[2900.0, 0.1], excitation_amplitude=[70.71, 70.72], valid=[True, False]),
        'PlatformState': dict(
            q=[-0.011961, -0.002953, 0.5204], q_dot=[1e-3, -2e-4, 0.3],
            covariance=[float(i) * 1.1e-7 - 1e-6 for i in range(36)], model='EKF3 µ',
            innovation=[1.5e-5, -2.5e-5], nis=1.2345, valid=True),
        'VoltageCommand': dict(voltage=[2900.0, 0.5]),
        'CameraMeasurement': dict(q=[0.001, -0.002, -0.17453292519943295], length=[0.0381, 0.0392]),
    }


FRAME_ID = {'PlatformState': 'tplatform_base', 'CameraMeasurement': 'tplatform_base'}
