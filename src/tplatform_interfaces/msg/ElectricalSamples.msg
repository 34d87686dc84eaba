# A block of consecutive 10 kHz samples of both high-voltage amplifier channels,
# as the real-time target delivers them (Section V-A: T_s = 100 us).
# Samples travel in blocks because one DDS message per 10 kHz sample is far
# beyond what rclpy sustains.

# stamp: measurement time of the block's FIRST sample (not the publish time).
# frame_id: unused (empty).
std_msgs/Header header

# Sample period T_s between consecutive samples [s]. Nominal 1.0e-4.
float64 sample_period

# Sequence index of the block's first sample, counted from driver start [samples].
# The next block's first_sequence equals this one's plus the block length; any
# other value is a gap (larger), a duplicate or a reordering (smaller or equal).
uint64 first_sequence

# Monitored voltage v_DE1[k] on actuator 1, one entry per sample [V].
float64[] voltage_1
# Monitored current i_DE1[k] into actuator 1, one entry per sample [A].
float64[] current_1
# Monitored voltage v_DE2[k] on actuator 2 [V].
float64[] voltage_2
# Monitored current i_DE2[k] into actuator 2 [A].
float64[] current_2
