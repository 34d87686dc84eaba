"""Simulated hardware of the T-Platform: two HV amplifier channels with DEA loads, the robot, a camera.

Pure core (no rclpy):

* :mod:`.parameters` -- ``AMPLIFIER_SIM_PARAMS`` (node ``amplifier_sim``), ``load_values``,
  ``check_rating``; the YAML is ``config/hw_sim/amplifier_sim.yaml``;
* :mod:`.simulator` -- ``HardwareSimulator`` (``next_block()``, ``command()``,
  ``reconfigure()``), ``BlockOutput``, ``ElectricalBlock``, ``AppliedVoltage``;
* :mod:`.scenarios` -- ``scenario_inputs(name, t, shape)``, ``DURATIONS``;
* :mod:`.electrical`, :mod:`.plant`, :mod:`.blocks`, :mod:`.camera` -- the compiled pieces;
* :mod:`.offline` -- ``simulate_to_bag``; :mod:`.messages` -- rosbags message builders.

Executables: ``amplifier_sim`` (node), ``simulate`` (offline bag writer).
"""
