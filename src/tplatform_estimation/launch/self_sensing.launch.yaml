# The live self-sensing system: simulated amplifier + plant, actuator-level RLS,
# system-level EKF, and a recorder so that every run leaves a bag behind.
#   robot PC:    ros2 launch tplatform_estimation self_sensing.launch.yaml scenario:=steps
#   this machine: ./tplatform demo --scenario steps   (reads this same file)
# On the real robot, replace the amplifier_sim node by the amplifier driver.
launch:
- arg:
    name: scenario
    default: sine
    description: amplifier_sim scenario (sine, modulated_sine, steps, stairs, manual_pushing, external)
- arg:
    name: seed
    default: "1"
    description: random seed of the simulated noise
- arg:
    name: bag
    default: bags/demo
    description: folder of the bag that the recorder writes (must not exist)
- arg:
    name: model
    default: EKF2
    description: pose estimator model (EKF2 or EKF3)
- node:
    pkg: tplatform_hw_sim
    exec: amplifier_sim
    name: amplifier_sim
    output: screen
    param:
    - from: $(find-pkg-share tplatform_hw_sim)/config/hw_sim/amplifier_sim.yaml
    - name: scenario
      value: $(var scenario)
    - name: seed
      value: $(var seed)
- node:
    pkg: tplatform_estimation
    exec: capacitance_estimator
    name: capacitance_estimator
    output: screen
    param:
    - from: $(find-pkg-share tplatform_estimation)/config/estimation/capacitance_estimator.yaml
- node:
    pkg: tplatform_estimation
    exec: pose_estimator
    name: pose_estimator
    output: screen
    param:
    # the node reads the installed calibration by itself (parameter calibration: auto)
    - from: $(find-pkg-share tplatform_estimation)/config/estimation/pose_estimator.yaml
    - name: model
      value: $(var model)
- node:
    pkg: tplatform_estimation
    exec: recorder
    name: recorder
    output: screen
    param:
    - name: output
      value: $(var bag)
