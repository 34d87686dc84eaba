# Step 6: what the estimators run, per configuration: the tuned noise of step 5 with
# the velocity process noise widened as far as the calibration alpha RMS allows
# (widening_tolerance), and the numbers of the published covariance fitted on the
# calibration run (covariance_fit); written to estimator_noise.yaml.
calibration_step:
  step: 6
  name: estimator_noise
  date: '2026-12-15T16:56:06+00:00'
  bag: sine
  bag_path: bags/sine
  bag_sha256: 5f7b9e8e2bbde3c9583669de3e4ee4d5049102b1d25ab295402b600cf89b2622
  bag_duration_s: 39.9999
  start_file: paper_appendix.yaml
  settings: {rk45_max_substeps: 512, tuning_max_steps: 80000, widening_tolerance: 0.05}
  upstream: {noise: 09cbebaf6e9c7e495c2a090efd31a3e66e57c67986188d7fc3249f5a72f00f74}
  seconds: 152.58
  result:
    estimator_noise_file: estimator_noise.yaml
    configurations:
    - {model: EKF2, integrator: fwe, update_rate: 400.0, diverged: true, ekf2_d_y: 0.0,
      message: 'diverges in the first 0.25 s with every start value tried (50 recoveries
        in 100 steps: covariance not positive definite)'}
    - {model: EKF2, integrator: fwe, update_rate: 1000.0, diverged: true, ekf2_d_y: 0.0,
      message: 'diverges in the first 0.25 s with every start value tried (62 recoveries
        in 250 steps: covariance not positive definite)'}
    - model: EKF2
      integrator: fwe
      update_rate: 3200.0
      diverged: false
      ekf2_d_y: 0.0
      origin: tuned, velocity noise widened x10 (q_x_dot), x1 (alpha_dot)
      widening:
        S_f: [1.513960813763886e-10, 6.1951449252288764e-09, 0.014721610416703957,
          145.12634472781477]
        velocity_noise_factors: [10.0, 1.0]
        alpha_rms_tuned_deg: 0.5489201965608215
        alpha_rms_widened_deg: 0.544868300646547
        passes: 4
      S_f_ekf2: [1.513960813763886e-10, 6.1951449252288764e-09, 0.014721610416703957,
        145.12634472781477]
      S_h: [1.069462042026109e-07, 5.641387157761622e-09]
      covariance_scale: [7.5246036055689425, 8.552853613251184, 3.2948805611024383,
        7.5246036055689425, 8.552853613251184, 3.2948805611024383]
      covariance_nis_reference: 0.18548932592901732
      covariance_nis_state_share: 0.09227918307084304
      ekf2_constraint_variance: [9.088930799982576e-10, 4.2797903606067927e-10]
      covariance_fit:
        model: EKF2
        integrator: fwe
        update_rate_hz: 3200.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        constraint_error: {eps_mean_um: 23.70830832142509, eps_rms_um: 30.147853654916425,
          eps_dot_rms_um_s: 20.6876541942454, camera_eps_rms_um: 46.610756742122724,
          camera_raw_rms_um: 51.17761769438231, camera_noise_rms_um: 21.132579321961966}
        nis_mean_percentiles: {p5: 0.08174110558050024, p50: 0.18548932592901732,
          p95: 0.542337193241573, p99: 0.6044865244002068}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.03725427823055842, 7.361139512483459, 8.261546430876766, 2.8398134704972002]
        - [0.08414438933847203, 7.508117702541161, 8.519299032549426, 3.2396317319870307]
        - [0.09118351335647176, 7.522480150688818, 8.548468327980704, 3.2876243983462135]
        - [0.09214835488544415, 7.524351558113474, 8.55233209452251, 3.2940170728670317]
        - [0.09227918307084304, 7.5246036055689425, 8.552853613251184, 3.2948805611024383]
        calibration_run_unscaled:
          coverage_q_x: 0.44819193324061196
          coverage_q_y: 0.47357440890125174
          coverage_alpha: 0.5187760778859527
          nees_mean: 24.550563814560235
          nees_median: 22.910926979040042
          normalised_variance: [7.835300958292358, 5.768547879905153, 4.875188605335738]
          consistency_samples: 2876
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9989568845618915
          coverage_q_y: 0.9920027816411683
          coverage_alpha: 0.9808762169680111
          nees_mean: 4.038320712819774
          nees_median: 3.4019389669467293
          normalised_variance: [0.9999999999980587, 0.9999999999997163, 1.0000000000000009]
          consistency_samples: 2876
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.1646270439194058, q_y_dot: 0.10265511149516617,
          alpha_dot: 0.24270116514012743, camera_frame_s: 0.008333332999999499}
        covariance_scale: [7.5246036055689425, 8.552853613251184, 3.2948805611024383,
          7.5246036055689425, 8.552853613251184, 3.2948805611024383]
        covariance_nis_reference: 0.18548932592901732
        covariance_nis_state_share: 0.09227918307084304
        ekf2_constraint_variance: [9.088930799982576e-10, 4.2797903606067927e-10]
    - model: EKF2
      integrator: fwe
      update_rate: 25600.0
      diverged: false
      ekf2_d_y: 0.0
      origin: tuned, velocity noise widened x10 (q_x_dot), x10 (alpha_dot)
      widening:
        S_f: [4.29835624654463e-10, 7.670534609482966e-09, 0.03150641175648633, 642.0091768877887]
        velocity_noise_factors: [10.0, 10.0]
        alpha_rms_tuned_deg: 0.2931102472918476
        alpha_rms_widened_deg: 0.3021424578066582
        passes: 5
      S_f_ekf2: [4.29835624654463e-10, 7.670534609482966e-09, 0.03150641175648633,
        642.0091768877887]
      S_h: [8.513783803588124e-08, 2.536876060847805e-07]
      covariance_scale: [1.8880673643723473, 0.12440870443337806, 0.48713713443999995,
        1.8880673643723473, 0.12440870443337806, 0.48713713443999995]
      covariance_nis_reference: 0.013870635333672972
      covariance_nis_state_share: 0.00549165588019478
      ekf2_constraint_variance: [4.727726265187402e-09, 7.14217201142948e-11]
      covariance_fit:
        model: EKF2
        integrator: fwe
        update_rate_hz: 25600.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        constraint_error: {eps_mean_um: 68.582060564283, eps_rms_um: 68.7584632258997,
          eps_dot_rms_um_s: 8.451137208346271, camera_eps_rms_um: 53.26866182336953,
          camera_raw_rms_um: 57.209982738627495, camera_noise_rms_um: 20.867002480029313}
        nis_mean_percentiles: {p5: 0.006452675196163597, p50: 0.013870635333672972,
          p95: 0.028684423344582263, p99: 0.03607529615452314}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.006893585226191614, 1.9388058474430598, 0.13226173651304096, 0.5010489110959223]
        - [0.005634190524431387, 1.8938466789456119, 0.1253248933931986, 0.48875528257913714]
        - [0.005506258616956689, 1.8886668901474897, 0.12450400340865908, 0.4873054049010791]
        - [0.00549165588019478, 1.8880673643723473, 0.12440870443337806, 0.48713713443999995]
        calibration_run_unscaled:
          coverage_q_x: 0.8814229249011858
          coverage_q_y: 0.9960474308300395
          coverage_alpha: 0.9881422924901185
          nees_mean: 6.254087110063728
          nees_median: 4.991036464302456
          normalised_variance: [2.369772904627998, 0.6570329817521071, 0.623888049271526]
          consistency_samples: 253
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9881422924901185
          coverage_q_y: 0.9762845849802372
          coverage_alpha: 0.9723320158102767
          nees_mean: 3.452757208804095
          nees_median: 2.2338338116466403
          normalised_variance: [0.9999999999904396, 1.0000000000000024, 0.9999999999869815]
          consistency_samples: 253
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.8118957263330788, q_y_dot: 12.983230497383614,
          alpha_dot: 1.811501718907254, camera_frame_s: 0.008333333000001275}
        covariance_scale: [1.8880673643723473, 0.12440870443337806, 0.48713713443999995,
          1.8880673643723473, 0.12440870443337806, 0.48713713443999995]
        covariance_nis_reference: 0.013870635333672972
        covariance_nis_state_share: 0.00549165588019478
        ekf2_constraint_variance: [4.727726265187402e-09, 7.14217201142948e-11]
    - model: EKF2
      integrator: rk4
      update_rate: 400.0
      diverged: false
      ekf2_d_y: 0.0
      origin: tuned, velocity noise widened x100 (q_x_dot), x10 (alpha_dot)
      widening:
        S_f: [4.0005298688786675e-10, 2.295453167600449e-08, 0.09774380518071991,
          1507.7451020558997]
        velocity_noise_factors: [100.0, 10.0]
        alpha_rms_tuned_deg: 0.5400721538864626
        alpha_rms_widened_deg: 0.5306489500234017
        passes: 6
      S_f_ekf2: [4.0005298688786675e-10, 2.295453167600449e-08, 0.09774380518071991,
        1507.7451020558997]
      S_h: [1.3454897932889696e-08, 9.313201462374599e-10]
      covariance_scale: [1.240816696953461, 1.6305107201050113, 0.8538775367187273,
        1.240816696953461, 1.6305107201050113, 0.8538775367187273]
      covariance_nis_reference: 0.7549704686229238
      covariance_nis_state_share: 0.25572926254649075
      ekf2_constraint_variance: [8.758095908817927e-10, 2.82527064724427e-10]
      covariance_fit:
        model: EKF2
        integrator: rk4
        update_rate_hz: 400.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        constraint_error: {eps_mean_um: 23.58217774120342, eps_rms_um: 29.594080335124332,
          eps_dot_rms_um_s: 16.808541421682815, camera_eps_rms_um: 48.74571893641761,
          camera_raw_rms_um: 53.12659347126671, camera_noise_rms_um: 21.125572636807192}
        nis_mean_percentiles: {p5: 0.40973288881795583, p50: 0.7549704686229238, p95: 3.537616431786719,
          p99: 3.674336804306433}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.3615333398877525, 1.2538464482148077, 1.6475551327993812, 0.8778661284777833]
        - [0.26381474852760367, 1.2419940097199584, 1.6320087188860042, 0.8558934567794163]
        - [0.2563499789071434, 1.2409083972327761, 1.6306271270826496, 0.8540335774071829]
        - [0.25572926254649075, 1.240816696953461, 1.6305107201050113, 0.8538775367187273]
        calibration_run_unscaled:
          coverage_q_x: 0.9927179267509103
          coverage_q_y: 0.902120368387235
          coverage_alpha: 0.9522381666309703
          nees_mean: 8.624925041741506
          nees_median: 6.4416292475376284
          normalised_variance: [1.3403118028587633, 1.6831782546459886, 1.275930909194937]
          consistency_samples: 4669
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9991432855001071
          coverage_q_y: 0.9839366031270079
          coverage_alpha: 0.9627329192546584
          nees_mean: 4.914664120903813
          nees_median: 3.828186214342643
          normalised_variance: [0.9999999999997896, 1.0000000000093576, 0.999999999999852]
          consistency_samples: 4669
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.0538503217139046, q_y_dot: 0.03416367729728593,
          alpha_dot: 0.08225130369656473, camera_frame_s: 0.008333333000000387}
        covariance_scale: [1.240816696953461, 1.6305107201050113, 0.8538775367187273,
          1.240816696953461, 1.6305107201050113, 0.8538775367187273]
        covariance_nis_reference: 0.7549704686229238
        covariance_nis_state_share: 0.25572926254649075
        ekf2_constraint_variance: [8.758095908817927e-10, 2.82527064724427e-10]
    - model: EKF2
      integrator: rk4
      update_rate: 1000.0
      diverged: false
      ekf2_d_y: 0.0
      origin: tuned, velocity noise widened x100 (q_x_dot), x1 (alpha_dot)
      widening:
        S_f: [6.717166942261409e-10, 3.264975702371039e-08, 0.12733479113898954, 167.9976993079615]
        velocity_noise_factors: [100.0, 1.0]
        alpha_rms_tuned_deg: 0.5780933990115477
        alpha_rms_widened_deg: 0.5729718080650015
        passes: 5
      S_f_ekf2: [6.717166942261409e-10, 3.264975702371039e-08, 0.12733479113898954,
        167.9976993079615]
      S_h: [3.649959952076209e-08, 2.18640084284067e-09]
      covariance_scale: [2.3947788833327537, 2.8719318443136466, 1.294251388650787,
        2.3947788833327537, 2.8719318443136466, 1.294251388650787]
      covariance_nis_reference: 0.4655934931637111
      covariance_nis_state_share: 0.11477506626376943
      ekf2_constraint_variance: [8.758095908817927e-10, 2.82527064724427e-10]
      covariance_fit:
        model: EKF2
        integrator: rk4
        update_rate_hz: 1000.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        constraint_error: {eps_mean_um: 23.58217774120342, eps_rms_um: 29.594080335124332,
          eps_dot_rms_um_s: 16.808541421682815, camera_eps_rms_um: 48.74571893641761,
          camera_raw_rms_um: 53.12659347126671, camera_noise_rms_um: 21.125572636807192}
        nis_mean_percentiles: {p5: 0.3005795651735928, p50: 0.4655934931637111, p95: 1.5231851122553326,
          p99: 1.631554450134296}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.1418936166519418, 2.406803437416311, 2.8887145808858943, 1.3129244223959096]
        - [0.11597854684513896, 2.395368443969642, 2.8727416303238473, 1.2951250330260604]
        - [0.11477506626376943, 2.3947788833327537, 2.8719318443136466, 1.294251388650787]
        calibration_run_unscaled:
          coverage_q_x: 0.7421289355322339
          coverage_q_y: 0.7282073249089741
          coverage_alpha: 0.8757763975155279
          nees_mean: 12.997962019380507
          nees_median: 10.21279125256132
          normalised_variance: [2.552208443478017, 2.6615389893591055, 1.7950415462187679]
          consistency_samples: 4669
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9903619618762047
          coverage_q_y: 0.9766545298779182
          coverage_alpha: 0.9605911330049262
          nees_mean: 5.062208656629973
          nees_median: 3.954809556777981
          normalised_variance: [0.9999999999999137, 1.0000000000107692, 0.9999999999999969]
          consistency_samples: 4669
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.07628335719884559, q_y_dot: 0.047425003679268295,
          alpha_dot: 0.13660401377113762, camera_frame_s: 0.008333333000000387}
        covariance_scale: [2.3947788833327537, 2.8719318443136466, 1.294251388650787,
          2.3947788833327537, 2.8719318443136466, 1.294251388650787]
        covariance_nis_reference: 0.4655934931637111
        covariance_nis_state_share: 0.11477506626376943
        ekf2_constraint_variance: [8.758095908817927e-10, 2.82527064724427e-10]
    - model: EKF2
      integrator: rk4
      update_rate: 3200.0
      diverged: false
      ekf2_d_y: 0.0
      origin: tuned, velocity noise widened x100 (q_x_dot), x10 (alpha_dot)
      widening:
        S_f: [5.909851894630265e-09, 3.812591268808088e-08, 0.15066672949453663, 1812.1477186518682]
        velocity_noise_factors: [100.0, 10.0]
        alpha_rms_tuned_deg: 0.5341357257695335
        alpha_rms_widened_deg: 0.5487196023301072
        passes: 6
      S_f_ekf2: [5.909851894630265e-09, 3.812591268808088e-08, 0.15066672949453663,
        1812.1477186518682]
      S_h: [1.0785094314752925e-07, 6.461550906568184e-09]
      covariance_scale: [0.8933381967504558, 1.1153409718243648, 0.5764933522514396,
        0.8933381967504558, 1.1153409718243648, 0.5764933522514396]
      covariance_nis_reference: 0.10569685487726478
      covariance_nis_state_share: 0.042714744740275486
      ekf2_constraint_variance: [9.088930799982576e-10, 4.2797903606067927e-10]
      covariance_fit:
        model: EKF2
        integrator: rk4
        update_rate_hz: 3200.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        constraint_error: {eps_mean_um: 23.70830832142509, eps_rms_um: 30.147853654916425,
          eps_dot_rms_um_s: 20.6876541942454, camera_eps_rms_um: 46.610756742122724,
          camera_raw_rms_um: 51.17761769438231, camera_noise_rms_um: 21.132579321961966}
        nis_mean_percentiles: {p5: 0.05147115236687813, p50: 0.10569685487726478,
          p95: 0.48834875798880795, p99: 0.5419032102129866}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.08014291587507677, 0.9034171394157554, 1.1330896946923186, 0.6261897659692095]
        - [0.04475355483490138, 0.8940791652539876, 1.1165113956612116, 0.5795941673431976]
        - [0.042813639268498405, 0.8933749023566167, 1.115398514329677, 0.5766450629019266]
        - [0.042714744740275486, 0.8933381967504558, 1.1153409718243648, 0.5764933522514396]
        calibration_run_unscaled:
          coverage_q_x: 0.9982614742698191
          coverage_q_y: 0.9794853963838664
          coverage_alpha: 0.9777468706536857
          nees_mean: 8.33488231009432
          nees_median: 6.2670931392443805
          normalised_variance: [0.9444264965407928, 1.2315715612974922, 1.0345782884656796]
          consistency_samples: 2876
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9968706536856745
          coverage_q_y: 0.9864394993045897
          coverage_alpha: 0.9694019471488178
          nees_mean: 4.828412307335548
          nees_median: 3.912497823686132
          normalised_variance: [1.0000000000000024, 0.9999999999999981, 0.999999999990406]
          consistency_samples: 2876
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.07327636393145837, q_y_dot: 0.04232688833399343,
          alpha_dot: 0.08788945469568207, camera_frame_s: 0.008333332999999499}
        covariance_scale: [0.8933381967504558, 1.1153409718243648, 0.5764933522514396,
          0.8933381967504558, 1.1153409718243648, 0.5764933522514396]
        covariance_nis_reference: 0.10569685487726478
        covariance_nis_state_share: 0.042714744740275486
        ekf2_constraint_variance: [9.088930799982576e-10, 4.2797903606067927e-10]
    - model: EKF2
      integrator: rk4
      update_rate: 25600.0
      diverged: false
      ekf2_d_y: 0.0
      origin: tuned, velocity noise widened x10 (q_x_dot), x10 (alpha_dot)
      widening:
        S_f: [2.0985883383041708e-08, 1.2662257462070175e-07, 0.022432832144212794,
          482.81823300607414]
        velocity_noise_factors: [10.0, 10.0]
        alpha_rms_tuned_deg: 0.2939383892374072
        alpha_rms_widened_deg: 0.30205933817182035
        passes: 5
      S_f_ekf2: [2.0985883383041708e-08, 1.2662257462070175e-07, 0.022432832144212794,
        482.81823300607414]
      S_h: [5.8445168051628483e-08, 1.9976299866233522e-07]
      covariance_scale: [2.5667387056740343, 0.14464902379162423, 0.6802433598828759,
        2.5667387056740343, 0.14464902379162423, 0.6802433598828759]
      covariance_nis_reference: 0.019135064110978685
      covariance_nis_state_share: 0.00770921425867775
      ekf2_constraint_variance: [4.727726265187402e-09, 7.14217201142948e-11]
      covariance_fit:
        model: EKF2
        integrator: rk4
        update_rate_hz: 25600.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        constraint_error: {eps_mean_um: 68.582060564283, eps_rms_um: 68.7584632258997,
          eps_dot_rms_um_s: 8.451137208346271, camera_eps_rms_um: 53.26866182336953,
          camera_raw_rms_um: 57.209982738627495, camera_noise_rms_um: 20.867002480029313}
        nis_mean_percentiles: {p5: 0.008822411740217551, p50: 0.019135064110978685,
          p95: 0.03966850459508809, p99: 0.04963362699923486}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.007060076403811777, 2.54010278349027, 0.14086499824038004, 0.6726479511171073]
        - [0.007632192219858117, 2.563706051983025, 0.14422225433130545, 0.6793858420355103]
        - [0.007701230584534128, 2.566425875656907, 0.14460504935464416, 0.6801549890400169]
        - [0.00770921425867775, 2.5667387056740343, 0.14464902379162423, 0.6802433598828759]
        calibration_run_unscaled:
          coverage_q_x: 0.7193675889328063
          coverage_q_y: 0.9881422924901185
          coverage_alpha: 0.9841897233201581
          nees_mean: 8.005195041786521
          nees_median: 6.2862159159710345
          normalised_variance: [3.207039315840042, 0.7258322954945388, 0.8436751420729183]
          consistency_samples: 253
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9881422924901185
          coverage_q_y: 0.9723320158102767
          coverage_alpha: 0.9723320158102767
          nees_mean: 3.529423061541261
          nees_median: 2.276011486714785
          normalised_variance: [0.9999999999999775, 0.9999999999991354, 0.9999999999999469]
          consistency_samples: 253
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.7975537982382791, q_y_dot: 14.849714402266041,
          alpha_dot: 1.730279159433948, camera_frame_s: 0.008333333000001275}
        covariance_scale: [2.5667387056740343, 0.14464902379162423, 0.6802433598828759,
          2.5667387056740343, 0.14464902379162423, 0.6802433598828759]
        covariance_nis_reference: 0.019135064110978685
        covariance_nis_state_share: 0.00770921425867775
        ekf2_constraint_variance: [4.727726265187402e-09, 7.14217201142948e-11]
    - model: EKF2
      integrator: rk45
      update_rate: 400.0
      diverged: false
      ekf2_d_y: 0.0
      rk45_max_substeps: 512
      origin: tuned, velocity noise widened x100 (q_x_dot), x10 (alpha_dot)
      widening:
        S_f: [4.0005298688786675e-10, 2.295453167600449e-08, 0.09774380518071991,
          1507.7451020558997]
        velocity_noise_factors: [100.0, 10.0]
        alpha_rms_tuned_deg: 0.5427317898356402
        alpha_rms_widened_deg: 0.5311339549725227
        passes: 6
      S_f_ekf2: [4.0005298688786675e-10, 2.295453167600449e-08, 0.09774380518071991,
        1507.7451020558997]
      S_h: [1.3454897932889696e-08, 9.313201462374599e-10]
      covariance_scale: [1.2347289276071916, 1.6244871475768303, 0.8504498514638447,
        1.2347289276071916, 1.6244871475768303, 0.8504498514638447]
      covariance_nis_reference: 0.7407065630172767
      covariance_nis_state_share: 0.25841956638862534
      ekf2_constraint_variance: [8.758095908817927e-10, 2.82527064724427e-10]
      covariance_fit:
        model: EKF2
        integrator: rk45
        update_rate_hz: 400.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        constraint_error: {eps_mean_um: 23.58217774120342, eps_rms_um: 29.594080335124332,
          eps_dot_rms_um_s: 16.808541421682815, camera_eps_rms_um: 48.74571893641761,
          camera_raw_rms_um: 53.12659347126671, camera_noise_rms_um: 21.125572636807192}
        nis_mean_percentiles: {p5: 0.3933083801337098, p50: 0.7407065630172767, p95: 3.533452683675154,
          p99: 3.6703462502302417}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.365289246314151, 1.2478744053963788, 1.6416090080653425, 0.8746715988153044]
        - [0.2667949264476064, 1.2359467848165313, 1.6260307560753937, 0.8525382513536073]
        - [0.2590785679337936, 1.2348261846870565, 1.6246101303328913, 0.8506155736493689]
        - [0.25841956638862534, 1.2347289276071916, 1.6244871475768303, 0.8504498514638447]
        calibration_run_unscaled:
          coverage_q_x: 0.9935746412508032
          coverage_q_y: 0.9038337973870207
          coverage_alpha: 0.9522381666309703
          nees_mean: 8.580390642198743
          nees_median: 6.4143290280797505
          normalised_variance: [1.3345873768492607, 1.6782234188188132, 1.2730393431398286]
          consistency_samples: 4669
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9991432855001071
          coverage_q_y: 0.9841507817519811
          coverage_alpha: 0.9620903833797387
          nees_mean: 4.901571792848089
          nees_median: 3.824845077978668
          normalised_variance: [0.9999999999998663, 1.0000000000112366, 0.9999999999998898]
          consistency_samples: 4669
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.05424592458561328, q_y_dot: 0.03333204602609605,
          alpha_dot: 0.07613744214569625, camera_frame_s: 0.008333333000000387}
        covariance_scale: [1.2347289276071916, 1.6244871475768303, 0.8504498514638447,
          1.2347289276071916, 1.6244871475768303, 0.8504498514638447]
        covariance_nis_reference: 0.7407065630172767
        covariance_nis_state_share: 0.25841956638862534
        ekf2_constraint_variance: [8.758095908817927e-10, 2.82527064724427e-10]
    - model: EKF2
      integrator: rk45
      update_rate: 1000.0
      diverged: false
      ekf2_d_y: 0.0
      rk45_max_substeps: 512
      origin: tuned, velocity noise widened x100 (q_x_dot), x1 (alpha_dot)
      widening:
        S_f: [6.717166942261409e-10, 3.264975702371039e-08, 0.12733479113898954, 167.9976993079615]
        velocity_noise_factors: [100.0, 1.0]
        alpha_rms_tuned_deg: 0.5781195585141059
        alpha_rms_widened_deg: 0.5729829112543849
        passes: 5
      S_f_ekf2: [6.717166942261409e-10, 3.264975702371039e-08, 0.12733479113898954,
        167.9976993079615]
      S_h: [3.649959952076209e-08, 2.18640084284067e-09]
      covariance_scale: [2.394748899236098, 2.8718987188038416, 1.2942393755323551,
        2.394748899236098, 2.8718987188038416, 1.2942393755323551]
      covariance_nis_reference: 0.4655915198896181
      covariance_nis_state_share: 0.11477783503223077
      ekf2_constraint_variance: [8.758095908817927e-10, 2.82527064724427e-10]
      covariance_fit:
        model: EKF2
        integrator: rk45
        update_rate_hz: 1000.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        constraint_error: {eps_mean_um: 23.58217774120342, eps_rms_um: 29.594080335124332,
          eps_dot_rms_um_s: 16.808541421682815, camera_eps_rms_um: 48.74571893641761,
          camera_raw_rms_um: 53.12659347126671, camera_noise_rms_um: 21.125572636807192}
        nis_mean_percentiles: {p5: 0.3005757521732873, p50: 0.4655915198896181, p95: 1.5231844242343455,
          p99: 1.6315536150743775}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.14189640066546394, 2.406773066778903, 2.888680951445567, 1.3129121429964192]
        - [0.11598136033995993, 2.395338461609728, 2.8727085088633846, 1.2951130386531002]
        - [0.11477783503223077, 2.394748899236098, 2.8718987188038416, 1.2942393755323551]
        calibration_run_unscaled:
          coverage_q_x: 0.7421289355322339
          coverage_q_y: 0.7282073249089741
          coverage_alpha: 0.8757763975155279
          nees_mean: 12.997789838093025
          nees_median: 10.212526927712176
          normalised_variance: [2.5521750597461352, 2.6615134982613426, 1.7950266728941813]
          consistency_samples: 4669
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9903619618762047
          coverage_q_y: 0.9766545298779182
          coverage_alpha: 0.9605911330049262
          nees_mean: 5.062193908485344
          nees_median: 3.9548578664786924
          normalised_variance: [0.999999999999911, 1.000000000010767, 0.9999999999999988]
          consistency_samples: 4669
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.07628549364867945, q_y_dot: 0.04742580467277601,
          alpha_dot: 0.13660106971561164, camera_frame_s: 0.008333333000000387}
        covariance_scale: [2.394748899236098, 2.8718987188038416, 1.2942393755323551,
          2.394748899236098, 2.8718987188038416, 1.2942393755323551]
        covariance_nis_reference: 0.4655915198896181
        covariance_nis_state_share: 0.11477783503223077
        ekf2_constraint_variance: [8.758095908817927e-10, 2.82527064724427e-10]
    - model: EKF2
      integrator: rk45
      update_rate: 3200.0
      diverged: false
      ekf2_d_y: 0.0
      rk45_max_substeps: 512
      origin: tuned, velocity noise widened x100 (q_x_dot), x10 (alpha_dot)
      widening:
        S_f: [5.909851894630265e-09, 3.812591268808088e-08, 0.15066672949453663, 1812.1477186518682]
        velocity_noise_factors: [100.0, 10.0]
        alpha_rms_tuned_deg: 0.5341357272279801
        alpha_rms_widened_deg: 0.5487195681663386
        passes: 6
      S_f_ekf2: [5.909851894630265e-09, 3.812591268808088e-08, 0.15066672949453663,
        1812.1477186518682]
      S_h: [1.0785094314752925e-07, 6.461550906568184e-09]
      covariance_scale: [0.893337665313909, 1.1153403590267863, 0.5764929530410838,
        0.893337665313909, 1.1153403590267863, 0.5764929530410838]
      covariance_nis_reference: 0.10569662310637909
      covariance_nis_state_share: 0.04271481307982189
      ekf2_constraint_variance: [9.088930799982576e-10, 4.2797903606067927e-10]
      covariance_fit:
        model: EKF2
        integrator: rk45
        update_rate_hz: 3200.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        constraint_error: {eps_mean_um: 23.70830832142509, eps_rms_um: 30.147853654916425,
          eps_dot_rms_um_s: 20.6876541942454, camera_eps_rms_um: 46.610756742122724,
          camera_raw_rms_um: 51.17761769438231, camera_noise_rms_um: 21.132579321961966}
        nis_mean_percentiles: {p5: 0.05147103382905158, p50: 0.10569662310637909,
          p95: 0.4883487038031896, p99: 0.5419031708777168}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.0801430790426789, 0.903416639466733, 1.1330891134614058, 0.6261894290565457]
        - [0.044753633996186704, 0.8940786385724747, 1.1165107886941115, 0.5795937812779064]
        - [0.042813708490172825, 0.8933743712919286, 1.11539790203081, 0.5766446648886935]
        - [0.04271481307982189, 0.893337665313909, 1.1153403590267863, 0.5764929530410838]
        calibration_run_unscaled:
          coverage_q_x: 0.9982614742698191
          coverage_q_y: 0.9794853963838664
          coverage_alpha: 0.9777468706536857
          nees_mean: 8.33487452541784
          nees_median: 6.267089375082793
          normalised_variance: [0.9444260208604691, 1.2315710056811646, 1.0345777540450218]
          consistency_samples: 2876
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9968706536856745
          coverage_q_y: 0.9864394993045897
          coverage_alpha: 0.9694019471488178
          nees_mean: 4.828409637888013
          nees_median: 3.9124956638706756
          normalised_variance: [1.0, 0.9999999999999989, 0.9999999999904076]
          consistency_samples: 2876
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.07327645015481976, q_y_dot: 0.0423268644863213,
          alpha_dot: 0.08788911847061781, camera_frame_s: 0.008333332999999499}
        covariance_scale: [0.893337665313909, 1.1153403590267863, 0.5764929530410838,
          0.893337665313909, 1.1153403590267863, 0.5764929530410838]
        covariance_nis_reference: 0.10569662310637909
        covariance_nis_state_share: 0.04271481307982189
        ekf2_constraint_variance: [9.088930799982576e-10, 4.2797903606067927e-10]
    - model: EKF2
      integrator: rk45
      update_rate: 25600.0
      diverged: false
      ekf2_d_y: 0.0
      rk45_max_substeps: 512
      origin: tuned, velocity noise widened x10 (q_x_dot), x1 (alpha_dot)
      widening:
        S_f: [1.4666736651551158e-08, 4.7752375220685415e-08, 0.01880641592110989,
          150.72153439982935]
        velocity_noise_factors: [10.0, 1.0]
        alpha_rms_tuned_deg: 0.2464639720665055
        alpha_rms_widened_deg: 0.24212403165542115
        passes: 4
      S_f_ekf2: [1.4666736651551158e-08, 4.7752375220685415e-08, 0.01880641592110989,
        150.72153439982935]
      S_h: [1.2894126013662634e-07, 2.1809028946396405e-07]
      covariance_scale: [3.6539816161659, 1.0e-06, 0.3518580699474073, 3.6539816161659,
        1.0e-06, 0.3518580699474073]
      covariance_nis_reference: 0.018483748762523077
      covariance_nis_state_share: 0.0056185214762114275
      ekf2_constraint_variance: [4.727726265187402e-09, 7.14217201142948e-11]
      covariance_fit:
        model: EKF2
        integrator: rk45
        update_rate_hz: 25600.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        constraint_error: {eps_mean_um: 68.582060564283, eps_rms_um: 68.7584632258997,
          eps_dot_rms_um_s: 8.451137208346271, camera_eps_rms_um: 53.26866182336953,
          camera_raw_rms_um: 57.209982738627495, camera_noise_rms_um: 20.867002480029313}
        nis_mean_percentiles: {p5: 0.008766646473260193, p50: 0.018483748762523077,
          p95: 0.03512661404152704, p99: 0.04692418116973166}
        scale_notes: {q_x: ok, q_y: 'camera noise and floor alone explain the errors:
            lower bound', alpha: ok}
        iterations:
        - [0.004072213025044057, 3.520026033162204, 1.0e-06, 0.3289436266429143]
        - [0.005507037588683991, 3.645579021538215, 1.0e-06, 0.35044160025669224]
        - [0.005611607221298446, 3.653465263313191, 1.0e-06, 0.3517711110600571]
        - [0.0056185214762114275, 3.6539816161659, 1.0e-06, 0.3518580699474073]
        calibration_run_unscaled:
          coverage_q_x: 0.5059288537549407
          coverage_q_y: 0.9960474308300395
          coverage_alpha: 0.9802371541501976
          nees_mean: 14.991190426487822
          nees_median: 13.291575306292522
          normalised_variance: [4.641882242863566, 0.7114600630042333, 0.5410002662053163]
          consistency_samples: 253
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9881422924901185
          coverage_q_y: 0.9644268774703557
          coverage_alpha: 0.9604743083003953
          nees_mean: 4.4877817165323135
          nees_median: 3.1163641940815694
          normalised_variance: [1.0000000000000009, 0.9991453859106815, 0.9999999999999999]
          consistency_samples: 253
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 1.5385474804203794, q_y_dot: 1005713.0058785414,
          alpha_dot: 10.057043890585625, camera_frame_s: 0.008333333000001275}
        covariance_scale: [3.6539816161659, 1.0e-06, 0.3518580699474073, 3.6539816161659,
          1.0e-06, 0.3518580699474073]
        covariance_nis_reference: 0.018483748762523077
        covariance_nis_state_share: 0.0056185214762114275
        ekf2_constraint_variance: [4.727726265187402e-09, 7.14217201142948e-11]
    - {model: EKF3, integrator: fwe, update_rate: 400.0, diverged: true, message: 'diverges
        in the first 0.25 s with every start value tried (100 recoveries in 100 steps:
        covariance not positive definite)'}
    - {model: EKF3, integrator: fwe, update_rate: 1000.0, diverged: true, message: 'diverges
        in the first 0.25 s with every start value tried (250 recoveries in 250 steps:
        covariance not positive definite)'}
    - {model: EKF3, integrator: fwe, update_rate: 3200.0, diverged: true, message: 'diverges
        in the first 0.25 s with every start value tried (800 recoveries in 800 steps:
        covariance not positive definite)'}
    - {model: EKF3, integrator: fwe, update_rate: 25600.0, diverged: true, message: 'diverges
        in the first 0.25 s with every start value tried (6400 recoveries in 6400
        steps: covariance not positive definite)'}
    - {model: EKF3, integrator: rk4, update_rate: 400.0, diverged: true, message: 'diverges
        in the first 0.25 s with every start value tried (100 recoveries in 100 steps:
        covariance not positive definite)'}
    - {model: EKF3, integrator: rk4, update_rate: 1000.0, diverged: true, message: 'diverges
        in the first 0.25 s with every start value tried (250 recoveries in 250 steps:
        covariance not positive definite)'}
    - {model: EKF3, integrator: rk4, update_rate: 3200.0, diverged: true, message: 'diverges
        in the first 0.25 s with every start value tried (800 recoveries in 800 steps:
        covariance not positive definite)'}
    - model: EKF3
      integrator: rk4
      update_rate: 25600.0
      diverged: false
      origin: tuned, velocity noise widened x100 (q_x_dot), x1 (alpha_dot)
      widening:
        S_f: [1.9387579356324416e-10, 1.5804844798092642e-08, 8.30529167319807e-09,
          0.0058293699735940995, 0.06219515838522145, 90.94365036190587]
        velocity_noise_factors: [100.0, 1.0]
        alpha_rms_tuned_deg: 0.5967605244128639
        alpha_rms_widened_deg: 0.5843091182510054
        passes: 5
      S_f_ekf3: [1.9387579356324416e-10, 1.5804844798092642e-08, 8.30529167319807e-09,
        0.0058293699735940995, 0.06219515838522145, 90.94365036190587]
      S_h: [4.070170111927508e-09, 6.393772047364033e-09]
      covariance_scale: [96.05388635724572, 114.8421875058768, 54.642867755576596,
        96.05388635724572, 114.8421875058768, 54.642867755576596]
      covariance_nis_reference: 0.21613547286206145
      covariance_nis_state_share: 1.2495384095816482
      covariance_fit:
        model: EKF3
        integrator: rk4
        update_rate_hz: 25600.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        nis_mean_percentiles: {p5: 0.08635703078267686, p50: 0.21613547286206145,
          p95: 0.4804307203651088, p99: 0.6354609707767099}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.015575803267143942, 67.34988105101365, 76.05777199974949, 39.81903303936177]
        - [0.8521276002073228, 94.82586783173902, 113.16566312553422, 54.06820295168073]
        - [1.2329992925522542, 96.01651545852295, 114.7911980305728, 54.625455522944314]
        - [1.2495384095816482, 96.05388635724572, 114.8421875058768, 54.642867755576596]
        calibration_run_unscaled:
          coverage_q_x: 0.007905138339920948
          coverage_q_y: 0.039525691699604744
          coverage_alpha: 0.02766798418972332
          nees_mean: 112.28592226305364
          nees_median: 88.2861558255653
          normalised_variance: [96.55332101414882, 41.80904758221932, 26.024462551742523]
          consistency_samples: 253
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 1.0
          coverage_q_y: 1.0
          coverage_alpha: 1.0
          nees_mean: 3.250726670152248
          nees_median: 2.7707090354398485
          normalised_variance: [1.0000000000000002, 0.9999999999999994, 1.0000000000039408]
          consistency_samples: 253
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.05777034536371992, q_y_dot: 0.007913538153157679,
          alpha_dot: 0.07301865199161374, camera_frame_s: 0.008333333000001275}
        covariance_scale: [96.05388635724572, 114.8421875058768, 54.642867755576596,
          96.05388635724572, 114.8421875058768, 54.642867755576596]
        covariance_nis_reference: 0.21613547286206145
        covariance_nis_state_share: 1.2495384095816482
    - model: EKF3
      integrator: rk45
      update_rate: 400.0
      diverged: false
      rk45_max_substeps: 512
      origin: tuned, velocity noise widened x1 (q_x_dot), x10 (alpha_dot)
      widening:
        S_f: [1.0056450017242047e-10, 2.937642460098283e-09, 1.027848225595022e-08,
          0.0025112138757387007, 0.0018420490180921878, 10.004336502165588]
        velocity_noise_factors: [1.0, 10.0]
        alpha_rms_tuned_deg: 1.445396021098687
        alpha_rms_widened_deg: 1.4038270882279347
        passes: 4
      S_f_ekf3: [1.0056450017242047e-10, 2.937642460098283e-09, 1.027848225595022e-08,
        0.0025112138757387007, 0.0018420490180921878, 10.004336502165588]
      S_h: [2.3713589380049514e-09, 1.484989772740838e-10]
      covariance_scale: [140.95014242685085, 262.78270193135944, 40.90567907941105,
        140.95014242685085, 262.78270193135944, 40.90567907941105]
      covariance_nis_reference: 7.154454572296284
      covariance_nis_state_share: 18.196673355645785
      covariance_fit:
        model: EKF3
        integrator: rk45
        update_rate_hz: 400.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        nis_mean_percentiles: {p5: 3.740662928524325, p50: 7.154454572296284, p95: 24.483178374529917,
          p99: 26.889489593925763}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.22399186572021534, 124.33508982517954, 217.39598068464372, 21.8403960159664]
        - [16.271874452234492, 140.71998722787646, 261.43121738801113, 40.019701906040595]
        - [18.14016761804017, 140.94394496908652, 262.7455200109297, 40.88117445845818]
        - [18.196673355645785, 140.95014242685085, 262.78270193135944, 40.90567907941105]
        calibration_run_unscaled:
          coverage_q_x: 0.1323623902334547
          coverage_q_y: 0.14842578710644677
          coverage_alpha: 0.35467980295566504
          nees_mean: 167.1457740248494
          nees_median: 157.33861731550786
          normalised_variance: [130.84430856545217, 48.84364949065648, 18.693174583412812]
          consistency_samples: 4669
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 0.9997858213750268
          coverage_q_y: 0.9985007496251874
          coverage_alpha: 0.9845791390019276
          nees_mean: 3.5930042445431876
          nees_median: 2.6475397986271534
          normalised_variance: [0.9999999999973728, 1.0000000000154434, 0.9999999999999961]
          consistency_samples: 4669
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.004012336330592339, q_y_dot: -0.00398102028380362,
          alpha_dot: 0.014103640190613382, camera_frame_s: 0.008333333000000387}
        covariance_scale: [140.95014242685085, 262.78270193135944, 40.90567907941105,
          140.95014242685085, 262.78270193135944, 40.90567907941105]
        covariance_nis_reference: 7.154454572296284
        covariance_nis_state_share: 18.196673355645785
    - model: EKF3
      integrator: rk45
      update_rate: 1000.0
      diverged: false
      rk45_max_substeps: 512
      origin: tuned, velocity noise widened x1 (q_x_dot), x10000 (alpha_dot)
      widening:
        S_f: [1.0056450017242047e-10, 2.937642460098283e-09, 1.027848225595022e-08,
          0.007941155539153345, 0.0018420490180921878, 10004.336502165586]
        velocity_noise_factors: [1.0, 10000.0]
        alpha_rms_tuned_deg: 0.5019337566397408
        alpha_rms_widened_deg: 0.4005844779354653
        passes: 6
      S_f_ekf3: [1.0056450017242047e-10, 2.937642460098283e-09, 1.027848225595022e-08,
        0.007941155539153345, 0.0018420490180921878, 10004.336502165586]
      S_h: [5.9283973450123775e-09, 3.7124744318520935e-10]
      covariance_scale: [69.38127242022028, 95.27526777413196, 8.818394853648801,
        69.38127242022028, 95.27526777413196, 8.818394853648801]
      covariance_nis_reference: 2.1232329140524273
      covariance_nis_state_share: 5.551004516276939
      covariance_fit:
        model: EKF3
        integrator: rk45
        update_rate_hz: 1000.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        nis_mean_percentiles: {p5: 1.0770618061033719, p50: 2.1232329140524273, p95: 7.324999569894286,
          p99: 7.876454448323838}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.38157983544831764, 52.44320776993971, 83.20222961076504, 7.3502431395006775]
        - [4.621735778691457, 68.14170240850234, 94.71585220975882, 8.707921603700141]
        - [5.482705770141665, 69.29895239744565, 95.23899892586245, 8.811059784453745]
        - [5.546231619806477, 69.37556012863996, 95.27275494141931, 8.817885873604869]
        - [5.551004516276939, 69.38127242022028, 95.27526777413196, 8.818394853648801]
        calibration_run_unscaled:
          coverage_q_x: 0.039194688370100664
          coverage_q_y: 0.19147569072606554
          coverage_alpha: 0.5330905975583636
          nees_mean: 100.32936216417936
          nees_median: 95.56847664729176
          normalised_variance: [77.62371965407561, 33.26724588214286, 6.6980101451378555]
          consistency_samples: 4669
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 1.0
          coverage_q_y: 0.9942171771257229
          coverage_alpha: 0.9623045620047119
          nees_mean: 3.50151434324571
          nees_median: 2.78681595279254
          normalised_variance: [0.9999999999994457, 1.0000000000072204, 0.9999999999999727]
          consistency_samples: 4669
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.032479103733521815, q_y_dot: 0.019334366800644594,
          alpha_dot: 0.05117497521067745, camera_frame_s: 0.008333333000000387}
        covariance_scale: [69.38127242022028, 95.27526777413196, 8.818394853648801,
          69.38127242022028, 95.27526777413196, 8.818394853648801]
        covariance_nis_reference: 2.1232329140524273
        covariance_nis_state_share: 5.551004516276939
    - model: EKF3
      integrator: rk45
      update_rate: 3200.0
      diverged: false
      rk45_max_substeps: 512
      origin: tuned, velocity noise widened x1 (q_x_dot), x10000 (alpha_dot)
      widening:
        S_f: [1.0056450017242047e-10, 9.28964112513088e-09, 1.027848225595022e-08,
          0.007941155539153345, 0.0018420490180921878, 10004.336502165586]
        velocity_noise_factors: [1.0, 10000.0]
        alpha_rms_tuned_deg: 0.5475818021292926
        alpha_rms_widened_deg: 0.5445927804112763
        passes: 6
      S_f_ekf3: [1.0056450017242047e-10, 9.28964112513088e-09, 1.027848225595022e-08,
        0.007941155539153345, 0.0018420490180921878, 10004.336502165586]
      S_h: [1.897087150403962e-08, 1.1879918181926707e-09]
      covariance_scale: [112.42467348607244, 80.20267167513694, 11.17397991143102,
        112.42467348607244, 80.20267167513694, 11.17397991143102]
      covariance_nis_reference: 0.600428828986918
      covariance_nis_state_share: 6.625512321955926
      covariance_fit:
        model: EKF3
        integrator: rk45
        update_rate_hz: 3200.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        nis_mean_percentiles: {p5: 0.2050588731340489, p50: 0.600428828986918, p95: 1.9518469077487444,
          p99: 2.188924204265143}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.18180244116585298, 44.417606335404834, 46.01528247751303, 6.392893743534271]
        - [2.498724537323361, 98.01528833613165, 73.08615814879182, 10.206496287551913]
        - [5.691167976213966, 110.70825373997332, 79.35675513498126, 11.059506515509579]
        - [6.511062634456568, 112.23720030946839, 80.11029971229352, 11.161486183194619]
        - [6.614109566717761, 112.40624614353716, 80.19359237355229, 11.172751964436653]
        - [6.625512321955926, 112.42467348607244, 80.20267167513694, 11.17397991143102]
        calibration_run_unscaled:
          coverage_q_x: 0.015994436717663423
          coverage_q_y: 0.03268428372739916
          coverage_alpha: 0.4443671766342142
          nees_mean: 148.29535498612694
          nees_median: 62.69567348652722
          normalised_variance: [122.6419023702194, 55.60147588256941, 9.188225239752542]
          consistency_samples: 2876
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 1.0
          coverage_q_y: 0.9996522948539638
          coverage_alpha: 0.9725312934631433
          nees_mean: 3.0459605707993234
          nees_median: 2.7521601351886984
          normalised_variance: [0.9999999999998329, 0.9999999999999999, 1.0000000000000406]
          consistency_samples: 2876
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.01922533777965125, q_y_dot: 0.023299936150350767,
          alpha_dot: 0.03592607006044446, camera_frame_s: 0.008333332999999499}
        covariance_scale: [112.42467348607244, 80.20267167513694, 11.17397991143102,
          112.42467348607244, 80.20267167513694, 11.17397991143102]
        covariance_nis_reference: 0.600428828986918
        covariance_nis_state_share: 6.625512321955926
    - model: EKF3
      integrator: rk45
      update_rate: 25600.0
      diverged: false
      rk45_max_substeps: 512
      origin: tuned, velocity noise widened x10 (q_x_dot), x100 (alpha_dot)
      widening:
        S_f: [1.0922784648732372e-10, 2.6654013211382173e-08, 1.9151053184471262e-09,
          0.0341721862616305, 0.005285241722785173, 85.23308597944634]
        velocity_noise_factors: [10.0, 100.0]
        alpha_rms_tuned_deg: 0.5509966582748319
        alpha_rms_widened_deg: 0.5544218485562286
        passes: 6
      S_f_ekf3: [1.0922784648732372e-10, 2.6654013211382173e-08, 1.9151053184471262e-09,
        0.0341721862616305, 0.005285241722785173, 85.23308597944634]
      S_h: [9.544677389260273e-08, 2.7268867927705025e-08]
      covariance_scale: [28.3474261415795, 31.85958496229345, 12.362760322985016,
        28.3474261415795, 31.85958496229345, 12.362760322985016]
      covariance_nis_reference: 0.025778720916523713
      covariance_nis_state_share: 0.1383928714242889
      covariance_fit:
        model: EKF3
        integrator: rk45
        update_rate_hz: 25600.0
        recoveries: 0
        camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
        nis_mean_percentiles: {p5: 0.011949972359333535, p50: 0.025778720916523713,
          p95: 0.05362023276048041, p99: 0.07293082109637924}
        scale_notes: {q_x: ok, q_y: ok, alpha: ok}
        iterations:
        - [0.008126696000294671, 23.337339277757184, 26.141349962885613, 10.060597961963323]
        - [0.11327899759483251, 28.17587183287635, 31.67357027164346, 12.28547301853245]
        - [0.13759610463877087, 28.342832241763627, 31.854617025416193, 12.36069286228162]
        - [0.1383928714242889, 28.3474261415795, 31.85958496229345, 12.362760322985016]
        calibration_run_unscaled:
          coverage_q_x: 0.007905138339920948
          coverage_q_y: 0.21739130434782608
          coverage_alpha: 0.11462450592885376
          nees_mean: 42.35670632804352
          nees_median: 37.503612032681175
          normalised_variance: [29.00923975576662, 21.252777685872367, 10.221848162173103]
          consistency_samples: 253
          covariance_not_pd: 0
        calibration_run_fitted:
          coverage_q_x: 1.0
          coverage_q_y: 1.0
          coverage_alpha: 1.0
          nees_mean: 4.346766796003437
          nees_median: 3.614836503658516
          normalised_variance: [1.000000000007503, 0.9999999999999991, 1.0000000000011275]
          consistency_samples: 253
          covariance_not_pd: 0
        velocity_check: {q_x_dot: 0.00996744432857522, q_y_dot: 0.020721950824839356,
          alpha_dot: 0.02065773513906754, camera_frame_s: 0.008333333000001275}
        covariance_scale: [28.3474261415795, 31.85958496229345, 12.362760322985016,
          28.3474261415795, 31.85958496229345, 12.362760322985016]
        covariance_nis_reference: 0.025778720916523713
        covariance_nis_state_share: 0.1383928714242889
  fit:
    widened: [EKF2_fwe_3200Hz, EKF2_fwe_25600Hz, EKF2_rk4_400Hz, EKF2_rk4_1000Hz,
      EKF2_rk4_3200Hz, EKF2_rk4_25600Hz, EKF2_rk45_400Hz, EKF2_rk45_1000Hz, EKF2_rk45_3200Hz,
      EKF2_rk45_25600Hz, EKF3_rk4_25600Hz, EKF3_rk45_400Hz, EKF3_rk45_1000Hz, EKF3_rk45_3200Hz,
      EKF3_rk45_25600Hz]
