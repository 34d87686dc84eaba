# Step 5: S_f and S_h per estimator configuration, tuned by Nelder-Mead on the log10 of
# the diagonals, minimising the mean squared q error (mm, mm, deg) against the camera
# on the most active window of the calibration bag.
calibration_step:
  step: 5
  name: noise
  date: '2026-12-15T16:53:34+00:00'
  bag: sine
  bag_path: bags/sine
  bag_sha256: 5f7b9e8e2bbde3c9583669de3e4ee4d5049102b1d25ab295402b600cf89b2622
  bag_duration_s: 39.9999
  start_file: paper_appendix.yaml
  settings:
    rk45_max_substeps: 512
    tuning_window: 10.0
    tuning_max_steps: 80000
    tuning_max_evals: 60
    tuning_min_evals: 10
    tuning_time_budget: 25.0
    configurations: [EKF2_fwe_400Hz, EKF2_fwe_1000Hz, EKF2_fwe_3200Hz, EKF2_fwe_25600Hz,
      EKF2_rk4_400Hz, EKF2_rk4_1000Hz, EKF2_rk4_3200Hz, EKF2_rk4_25600Hz, EKF2_rk45_400Hz,
      EKF2_rk45_1000Hz, EKF2_rk45_3200Hz, EKF2_rk45_25600Hz, EKF3_fwe_400Hz, EKF3_fwe_1000Hz,
      EKF3_fwe_3200Hz, EKF3_fwe_25600Hz, EKF3_rk4_400Hz, EKF3_rk4_1000Hz, EKF3_rk4_3200Hz,
      EKF3_rk4_25600Hz, EKF3_rk45_400Hz, EKF3_rk45_1000Hz, EKF3_rk45_3200Hz, EKF3_rk45_25600Hz]
  upstream: {length_map: 3de2ba9bcb619625e58b89d3e91ef18c94b0d2e67c01cfeaf042d6d95627a9e4,
    reduced: 89c752347767999e4c455b41e3627383f9afd3f6d0c14286d07c04240a5a1be6}
  seconds: 265.86
  result:
    noise_file: noise_tuning.yaml
    tuning_windows_s:
      400Hz: [5.5009, 15.4999]
      1000Hz: [5.5009, 15.4999]
      3200Hz: [5.5009, 15.4999]
      25600Hz: [12.5009, 15.6249]
    configurations:
    - model: EKF2
      integrator: fwe
      update_rate: 400.0
      status: diverged
      S_f: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
      S_h: [1.566174524907664e-09, 1.566174524907664e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 23.383982107400605, q_y_mm: 4.439000488163346, alpha_deg: 11.941654084948993}
      recoveries: 50
      evaluations: 5
      seconds: 0.3
      message: 'diverges in the first 0.25 s with every start value tried (50 recoveries
        in 100 steps: covariance not positive definite)'
    - model: EKF2
      integrator: fwe
      update_rate: 1000.0
      status: diverged
      S_f: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
      S_h: [3.915436312269159e-09, 3.915436312269159e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 23.597716273122597, q_y_mm: 4.510959548267513, alpha_deg: 12.484243801578543}
      recoveries: 62
      evaluations: 5
      seconds: 0.1
      message: 'diverges in the first 0.25 s with every start value tried (62 recoveries
        in 250 steps: covariance not positive definite)'
    - model: EKF2
      integrator: fwe
      update_rate: 3200.0
      status: ok
      S_f: [1.513960813763886e-10, 6.1951449252288764e-09, 0.0014721610416703957,
        145.12634472781477]
      S_h: [1.069462042026109e-07, 5.641387157761622e-09]
      cost: 0.29662009953891744
      cost_start: 0.4973316047838734
      rms_error: {q_x_mm: 0.4502027309229995, q_y_mm: 0.05952502290485969, alpha_deg: 0.3006565686236818}
      recoveries: 0
      evaluations: 61
      seconds: 5.3
      message: ''
    - model: EKF2
      integrator: fwe
      update_rate: 25600.0
      status: ok
      S_f: [4.29835624654463e-10, 7.670534609482966e-09, 0.003150641175648633, 64.20091768877887]
      S_h: [8.513783803588124e-08, 2.536876060847805e-07]
      cost: 0.3308397962900006
      cost_start: 0.4894103062221321
      rms_error: {q_x_mm: 0.4864607447215985, q_y_mm: 0.05206610170308809, alpha_deg: 0.30246464452618604}
      recoveries: 0
      evaluations: 61
      seconds: 12.6
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 400.0
      status: ok
      S_f: [4.0005298688786675e-10, 2.295453167600449e-08, 0.0009774380518071991,
        150.77451020558996]
      S_h: [1.3454897932889696e-08, 9.313201462374599e-10]
      cost: 0.2960420286166785
      cost_start: 0.44083082285975256
      rms_error: {q_x_mm: 0.45508228496166026, q_y_mm: 0.058190589389905525, alpha_deg: 0.292499568952175}
      recoveries: 0
      evaluations: 61
      seconds: 4.0
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 1000.0
      status: ok
      S_f: [6.717166942261409e-10, 3.264975702371039e-08, 0.0012733479113898954, 167.9976993079615]
      S_h: [3.649959952076209e-08, 2.18640084284067e-09]
      cost: 0.2959713435394501
      cost_start: 0.29680918889415153
      rms_error: {q_x_mm: 0.45294662250971207, q_y_mm: 0.05852577253158304, alpha_deg: 0.29561027493318953}
      recoveries: 0
      evaluations: 61
      seconds: 3.7
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 3200.0
      status: ok
      S_f: [5.909851894630265e-09, 3.812591268808088e-08, 0.0015066672949453665, 181.21477186518683]
      S_h: [1.0785094314752925e-07, 6.461550906568184e-09]
      cost: 0.29582094375593543
      cost_start: 0.2961467121291098
      rms_error: {q_x_mm: 0.45311657891077894, q_y_mm: 0.0585495524545651, alpha_deg: 0.2950902566664942}
      recoveries: 0
      evaluations: 61
      seconds: 6.4
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 25600.0
      status: ok
      S_f: [2.0985883383041708e-08, 1.2662257462070175e-07, 0.0022432832144212793,
        48.281823300607414]
      S_h: [5.8445168051628483e-08, 1.9976299866233522e-07]
      cost: 0.327726728862944
      cost_start: 0.49416997134253593
      rms_error: {q_x_mm: 0.481802625108076, q_y_mm: 0.05120125865440933, alpha_deg: 0.3049121027675272}
      recoveries: 0
      evaluations: 61
      seconds: 10.6
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 400.0
      status: ok
      S_f: [4.0005298688786675e-10, 2.295453167600449e-08, 0.0009774380518071991,
        150.77451020558996]
      S_h: [1.3454897932889696e-08, 9.313201462374599e-10]
      cost: 0.29596935255680823
      cost_start: 0.4402204066519969
      rms_error: {q_x_mm: 0.4549941705887386, q_y_mm: 0.05818808237550335, alpha_deg: 0.29251291314493405}
      recoveries: 0
      evaluations: 61
      seconds: 6.1
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 1000.0
      status: ok
      S_f: [6.717166942261409e-10, 3.264975702371039e-08, 0.0012733479113898954, 167.9976993079615]
      S_h: [3.649959952076209e-08, 2.18640084284067e-09]
      cost: 0.29597050360118493
      cost_start: 0.296808511401875
      rms_error: {q_x_mm: 0.45294554256245484, q_y_mm: 0.05852574781602982, alpha_deg: 0.29561051388027937}
      recoveries: 0
      evaluations: 61
      seconds: 13.9
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 3200.0
      status: ok
      S_f: [5.909851894630265e-09, 3.812591268808088e-08, 0.0015066672949453665, 181.21477186518683]
      S_h: [1.0785094314752925e-07, 6.461550906568184e-09]
      cost: 0.29582093756054867
      cost_start: 0.29614670706729573
      rms_error: {q_x_mm: 0.4531165709577182, q_y_mm: 0.05854955224552095, alpha_deg: 0.29509025842259995}
      recoveries: 0
      evaluations: 61
      seconds: 20.9
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 25600.0
      status: ok
      S_f: [1.4666736651551158e-08, 4.7752375220685415e-08, 0.001880641592110989,
        150.72153439982935]
      S_h: [1.2894126013662634e-07, 2.1809028946396405e-07]
      cost: 0.35596647457862873
      cost_start: 0.4941699713349923
      rms_error: {q_x_mm: 0.5463152683563947, q_y_mm: 0.06152588726459598, alpha_deg: 0.23177719330342558}
      recoveries: 0
      evaluations: 22
      seconds: 26.3
      message: ''
    - model: EKF3
      integrator: fwe
      update_rate: 400.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [1.566174524907664e-09, 1.566174524907664e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 23.376082717361836, q_y_mm: 4.434688064334639, alpha_deg: 11.93615903931905}
      recoveries: 100
      evaluations: 5
      seconds: 0.4
      message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
        in 100 steps: covariance not positive definite)'
    - model: EKF3
      integrator: fwe
      update_rate: 1000.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [3.915436312269159e-09, 3.915436312269159e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 23.468668277436826, q_y_mm: 4.472465964469646, alpha_deg: 12.026039650671128}
      recoveries: 250
      evaluations: 5
      seconds: 0.5
      message: 'diverges in the first 0.25 s with every start value tried (250 recoveries
        in 250 steps: covariance not positive definite)'
    - model: EKF3
      integrator: fwe
      update_rate: 3200.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [1.2529396199261318e-08, 1.2529396199261318e-08]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 23.49999030048435, q_y_mm: 4.483153633861757, alpha_deg: 12.04191971481108}
      recoveries: 800
      evaluations: 5
      seconds: 1.3
      message: 'diverges in the first 0.25 s with every start value tried (800 recoveries
        in 800 steps: covariance not positive definite)'
    - model: EKF3
      integrator: fwe
      update_rate: 25600.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [1.0023516959409058e-07, 1.0023516959409058e-07]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 10.878807432371477, q_y_mm: 1.2644427519220716, alpha_deg: 9.078360256335829}
      recoveries: 6400
      evaluations: 5
      seconds: 19.8
      message: 'diverges in the first 0.25 s with every start value tried (6400 recoveries
        in 6400 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 400.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [1.566174524907664e-09, 1.566174524907664e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 23.376082717361836, q_y_mm: 4.434688064334639, alpha_deg: 11.93615903931905}
      recoveries: 100
      evaluations: 5
      seconds: 0.4
      message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
        in 100 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 1000.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [3.915436312269159e-09, 3.915436312269159e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 23.468668277436826, q_y_mm: 4.472465964469646, alpha_deg: 12.026039650671128}
      recoveries: 250
      evaluations: 5
      seconds: 1.1
      message: 'diverges in the first 0.25 s with every start value tried (250 recoveries
        in 250 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 3200.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [1.2529396199261318e-08, 1.2529396199261318e-08]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 23.49999030048435, q_y_mm: 4.483153633861757, alpha_deg: 12.04191971481108}
      recoveries: 800
      evaluations: 5
      seconds: 2.7
      message: 'diverges in the first 0.25 s with every start value tried (800 recoveries
        in 800 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 25600.0
      status: ok
      S_f: [1.9387579356324416e-10, 1.5804844798092642e-08, 8.30529167319807e-09,
        5.8293699735940996e-05, 0.06219515838522145, 90.94365036190587]
      S_h: [4.070170111927508e-09, 6.393772047364033e-09]
      cost: 1.5690286436752832
      cost_start: 2.195007674468692
      rms_error: {q_x_mm: 1.1126894531403504, q_y_mm: 0.14317818156486187, alpha_deg: 0.557181149061318}
      recoveries: 0
      evaluations: 61
      seconds: 22.7
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 400.0
      status: ok
      S_f: [1.0056450017242047e-10, 2.937642460098283e-09, 1.027848225595022e-08,
        0.0025112138757387007, 0.0018420490180921878, 1.0004336502165587]
      S_h: [2.3713589380049514e-09, 1.484989772740838e-10]
      cost: 0.5159345999311042
      cost_start: 0.7752053677412096
      rms_error: {q_x_mm: 0.6330870995362542, q_y_mm: 0.0819554184974136, alpha_deg: 0.32926984938009585}
      recoveries: 0
      evaluations: 29
      seconds: 25.5
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 1000.0
      status: ok
      S_f: [1.0056450017242047e-10, 2.937642460098283e-09, 1.027848225595022e-08,
        0.007941155539153345, 0.0018420490180921878, 1.0004336502165587]
      S_h: [5.9283973450123775e-09, 3.7124744318520935e-10]
      cost: 0.5046396500416231
      cost_start: 0.5180050147523262
      rms_error: {q_x_mm: 0.6179770716444026, q_y_mm: 0.08778870833381541, alpha_deg: 0.3391712423725107}
      recoveries: 0
      evaluations: 12
      seconds: 27.4
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 3200.0
      status: ok
      S_f: [1.0056450017242047e-10, 9.28964112513088e-09, 1.027848225595022e-08, 0.007941155539153345,
        0.0018420490180921878, 1.0004336502165587]
      S_h: [1.897087150403962e-08, 1.1879918181926707e-09]
      cost: 0.5006563110005495
      cost_start: 0.5049512751980358
      rms_error: {q_x_mm: 0.6167714973212297, q_y_mm: 0.08523109589606845, alpha_deg: 0.3361322528187871}
      recoveries: 0
      evaluations: 12
      seconds: 27.4
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 25600.0
      status: ok
      S_f: [1.0922784648732372e-10, 2.6654013211382173e-08, 1.9151053184471262e-09,
        0.00341721862616305, 0.005285241722785173, 0.8523308597944634]
      S_h: [9.544677389260273e-08, 2.7268867927705025e-08]
      cost: 1.746189698286992
      cost_start: 1.8155454719071131
      rms_error: {q_x_mm: 1.173770470303454, q_y_mm: 0.14694590154224954, alpha_deg: 0.5889477764204022}
      recoveries: 0
      evaluations: 17
      seconds: 26.4
      message: ''
  fit:
    diverged: [EKF2_fwe_400Hz, EKF2_fwe_1000Hz, EKF3_fwe_400Hz, EKF3_fwe_1000Hz, EKF3_fwe_3200Hz,
      EKF3_fwe_25600Hz, EKF3_rk4_400Hz, EKF3_rk4_1000Hz, EKF3_rk4_3200Hz]
    ok: [EKF2_fwe_3200Hz, EKF2_fwe_25600Hz, EKF2_rk4_400Hz, EKF2_rk4_1000Hz, EKF2_rk4_3200Hz,
      EKF2_rk4_25600Hz, EKF2_rk45_400Hz, EKF2_rk45_1000Hz, EKF2_rk45_3200Hz, EKF2_rk45_25600Hz,
      EKF3_rk4_25600Hz, EKF3_rk45_400Hz, EKF3_rk45_1000Hz, EKF3_rk45_3200Hz, EKF3_rk45_25600Hz]
