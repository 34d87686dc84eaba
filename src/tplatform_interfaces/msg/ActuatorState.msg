# Actuator-level self-sensing result for both DEAs (Section IV-A), one message
# per ElectricalSamples block. Index 0 = actuator 1, index 1 = actuator 2.

# stamp: measurement time of the LAST sample of the block that produced it.
std_msgs/Header header

# Sequence index of the last sample that went into these estimates [samples].
uint64 last_sequence

# RLS estimate of the series capacitance C_DEj, eq. (19) [F].
float64[2] capacitance
# RLS estimate of the series electrode resistance R_DEj, eq. (19) [Ohm].
float64[2] resistance
# Actuator length l_DEj reconstructed from capacitance and voltage, eq. (25) [m].
float64[2] length
# Low-frequency drive voltage v_DEj (sensing excitation removed) [V].
float64[2] drive_voltage
# RMS amplitude of the excitation seen in the block's voltage [V].
float64[2] excitation_amplitude
# True when the estimate of actuator j can be trusted (enough excitation,
# converged, finite, no recent input fault). Consumers must ignore invalid ones.
bool[2] valid
