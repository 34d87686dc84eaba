# Drive voltages for the two DEAs (low-frequency component, the sensing
# excitation is added by the driver). Index 0 = actuator 1.
# Also used for the voltage actually applied, as reported by the driver.

# stamp: time at which the command is meant to apply (or was applied).
std_msgs/Header header

# Drive voltage v_DEj [V]. The driver clamps to its rating [0, 3000] V.
float64[2] voltage
