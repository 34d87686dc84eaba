# The live self-sensing system: the simulated amplifier + plant (or, with sim:=false, the real
# amplifier driver started on its own), actuator-level RLS, system-level EKF, with
# control:=true the pose controller and its reference profile and, with record:=true, a
# recorder; every node in one namespace, so two platforms run side by side.
#   robot PC:     ros2 launch tplatform_estimation self_sensing.launch.yaml scenario:=steps
#                 ros2 launch tplatform_estimation self_sensing.launch.yaml sim:=false namespace:=robot_a
#   this machine: ./tplatform demo --scenario steps   (reads this same file)
#   closed loop:  ros2 launch tplatform_estimation self_sensing.launch.yaml control:=true
#                 (the simulated driver then follows the pose controller's commands)
# Topics are relative to the namespace: /tplatform/electrical ... with the default (root)
# namespace, /robot_a/tplatform/electrical ... with namespace:=robot_a; /diagnostics is shared.
launch:
- arg:
    name: sim
    default: "true"
    description: >-
      true: amplifier_sim simulates the amplifier and the platform; false: no simulator, the
      real amplifier driver publishes tplatform/electrical in the same namespace
- arg:
    name: namespace
    default: ""
    description: >-
      namespace of every node (robot_a or /robot_a); empty: the root namespace, topics /tplatform/...
- arg:
    name: composed
    default: "true"
    description: >-
      true: capacitance_estimator and pose_estimator run in one process (self_sensing, one
      executor, the actuator states handed over in process: less CPU); false: each in its own
      process (a node can be restarted alone)
- arg:
    name: record
    default: "false"
    description: >-
      true: a recorder writes the namespace's topics and /diagnostics to a bag; off by
      default, since a robot runs for hours (about 0.6 GB/h) and the recorder costs CPU
- arg:
    name: record_reliability
    default: publishers
    description: >-
      how the recorder subscribes: publishers (reliable where the publishers offer it, as
      ros2 bag record: reliable streams reach the bag complete) or best_effort (less CPU in
      the publishers; a stall of the machine loses messages from the bag)
- arg:
    name: bag
    default: ""
    description: >-
      folder of the bag the recorder writes (must not exist); empty: a new
      bags/self_sensing_<namespace>_<time>
- arg:
    name: use_sim_time
    default: "false"
    description: >-
      use_sim_time parameter of every node: true makes them follow /clock (the simulator
      then needs a /clock source too, since it paces on the node clock)
- arg:
    name: scenario
    default: sine
    description: amplifier_sim scenario (sine, modulated_sine, steps, stairs, manual_pushing, external)
- arg:
    name: seed
    default: "1"
    description: random seed of the simulated noise
- arg:
    name: control
    default: "false"
    description: >-
      true: also start the pose controller (tplatform_control) on the estimate and the
      reference publisher; the simulated driver then runs scenario external (it follows
      tplatform/voltage_command) whatever scenario says
- arg:
    name: profile
    default: staircase_sine
    description: >-
      reference_publisher profile with control:=true (staircase over both sides, sine at
      0.1 Hz, staircase_sine: both)
- arg:
    name: model
    default: EKF2
    description: pose estimator model (EKF2 or EKF3)
- arg:
    name: integrator
    default: auto
    description: pose estimator integrator (auto = the model's Table I integrator, fwe, rk4, rk45)
- group:
    children:
    - push-ros-namespace:
        namespace: $(var namespace)
    - group:
        if: $(var sim)
        children:
        - node:
            unless: $(var control)
            pkg: tplatform_hw_sim
            exec: amplifier_sim
            name: amplifier_sim
            output: screen
            param:
            - from: $(find-pkg-share tplatform_hw_sim)/config/hw_sim/amplifier_sim.yaml
            # a lifecycle node: configured and activated at once here, the simulator having
            # no operator to wait for (a real driver started by hand: autostart false, then
            # `ros2 lifecycle set <namespace>/amplifier_sim configure` and `activate`)
            - name: autostart
              value: "true"
            - name: scenario
              value: $(var scenario)
            - name: seed
              value: $(var seed)
            - name: use_sim_time
              value: $(var use_sim_time)
        # the same driver following the pose controller (control:=true)
        - node:
            if: $(var control)
            pkg: tplatform_hw_sim
            exec: amplifier_sim
            name: amplifier_sim
            output: screen
            param:
            - from: $(find-pkg-share tplatform_hw_sim)/config/hw_sim/amplifier_sim.yaml
            - name: autostart
              value: "true"
            - name: scenario
              value: external
            - name: seed
              value: $(var seed)
            - name: use_sim_time
              value: $(var use_sim_time)
    - group:
        unless: $(var composed)
        children:
        - node:
            pkg: tplatform_estimation
            exec: capacitance_estimator
            name: capacitance_estimator
            output: screen
            param:
            - from: $(find-pkg-share tplatform_estimation)/config/estimation/capacitance_estimator.yaml
            - name: use_sim_time
              value: $(var use_sim_time)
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
            - name: integrator
              value: $(var integrator)
            - name: use_sim_time
              value: $(var use_sim_time)
    # the same two nodes, with the same parameters, composed in one process
    - node:
        if: $(var composed)
        pkg: tplatform_estimation
        exec: self_sensing
        output: screen
        param:
        - from: $(find-pkg-share tplatform_estimation)/config/estimation/capacitance_estimator.yaml
        - from: $(find-pkg-share tplatform_estimation)/config/estimation/pose_estimator.yaml
        - name: use_sim_time
          value: $(var use_sim_time)
        # parameters of one node only: node-name prefix (a bare -p goes to both)
        ros_args: >-
          -p pose_estimator:model:=$(var model)
          -p pose_estimator:integrator:=$(var integrator)
    - node:
        if: $(var control)
        pkg: tplatform_control
        exec: pose_controller
        name: pose_controller
        output: screen
        param:
        - from: $(find-pkg-share tplatform_control)/config/control/pose_controller.yaml
        - name: use_sim_time
          value: $(var use_sim_time)
    - node:
        if: $(var control)
        pkg: tplatform_control
        exec: reference_publisher
        name: reference_publisher
        output: screen
        param:
        - from: $(find-pkg-share tplatform_control)/config/control/reference_publisher.yaml
        - name: profile
          value: $(var profile)
        - name: use_sim_time
          value: $(var use_sim_time)
    - node:
        if: $(var record)
        pkg: tplatform_estimation
        exec: recorder
        name: recorder
        output: screen
        param:
        - name: output
          value: $(var bag)
        - name: output_prefix
          value: bags/self_sensing
        - name: reliability
          value: $(var record_reliability)
        - name: use_sim_time
          value: $(var use_sim_time)
