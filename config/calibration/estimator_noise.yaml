# The noise the pose estimators run, per configuration (calibrate step 6), read by the
# pose_estimator node and by evaluate. S_f [SI^2/s], S_h [m^2]; origin says how it was made.
# diverged: refused by the node unless allow_unstable.
calibration: {bag: sine, bag_sha256: 9d889664fa2ee1ad442739dbef32fa22206ab896c5882167b9c17a2525f55432,
  date: '2026-12-25T00:51:29+00:00', platform_file: platform_identified.yaml, noise_tuning_sha256: 5e99009bf44212e5d6f9fd71e867b10676e0ab0c3309a6e45d7765ca310cfe52}
configurations:
- {model: EKF2, integrator: fwe, update_rate: 400.0, diverged: true, ekf2_d_y: 0.0,
  message: 'diverges in the first 0.25 s with every start value tried (50 recoveries
    in 100 steps: covariance not positive definite)'}
- {model: EKF2, integrator: fwe, update_rate: 1000.0, diverged: true, ekf2_d_y: 0.0,
  message: 'diverges in the first 0.25 s with every start value tried (54 recoveries
    in 250 steps: covariance not positive definite)'}
- model: EKF2
  integrator: fwe
  update_rate: 3200.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x10 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [2.2260376919321293e-10, 2.2706095189888712e-08, 0.011505661386484256, 162.5599704885534]
    velocity_noise_factors: [10.0, 1.0]
    alpha_rms_tuned_deg: 0.38459332107476923
    alpha_rms_widened_deg: 0.38764091608740725
    passes: 4
  S_f_ekf2: [2.2260376919321293e-10, 2.2706095189888712e-08, 0.011505661386484256,
    162.5599704885534]
  S_h: [2.7102983187068718e-08, 4.6010789846215234e-09]
  covariance_scale: [9.167397767158029, 10.230630813777266, 3.4274181697682637, 9.167397767158029,
    10.230630813777266, 3.4274181697682637]
  covariance_nis_reference: 0.2843998819116206
  covariance_nis_state_share: 0.1274748169903248
  ekf2_constraint_variance: [9.089063174102449e-10, 4.2799297434252377e-10]
  covariance_fit:
    model: EKF2
    integrator: fwe
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 23.708481958339984, eps_rms_um: 30.148073195649584,
      eps_dot_rms_um_s: 20.687991065894334, camera_eps_rms_um: 46.61003075872506,
      camera_raw_rms_um: 51.17695572223695, camera_noise_rms_um: 21.132577449674812}
    nis_mean_percentiles: {p5: 0.12670052751743763, p50: 0.2843998819116206, p95: 0.7334108338505625,
      p99: 0.8176420293804378}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.041379659983746174, 8.960688080588154, 10.107412916653109, 3.282640270438827]
    - [0.12404234846348852, 9.162123843676778, 10.227564028360007, 3.4235655565572127]
    - [0.12738680868483235, 9.167264305645338, 10.23055323688137, 3.4273206025159393]
    - [0.1274748169903248, 9.167397767158029, 10.230630813777266, 3.4274181697682637]
    calibration_run_unscaled:
      coverage_q_x: 0.42872044506258694
      coverage_q_y: 0.5246870653685675
      coverage_alpha: 0.6922809457579973
      nees_mean: 18.39809892918538
      nees_median: 18.18570326779672
      normalised_variance: [9.581862762996414, 5.6085592846564385, 3.331382846784219]
      consistency_samples: 2876
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9989568845618915
      coverage_q_y: 0.9853963838664812
      coverage_alpha: 0.9614047287899861
      nees_mean: 3.640239929607222
      nees_median: 2.937992191645723
      normalised_variance: [0.9999999999938862, 1.0000000000000027, 0.9999999999999947]
      consistency_samples: 2876
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.1401027742406364, q_y_dot: 0.08370823194137922, alpha_dot: 0.22580395672318354,
      camera_frame_s: 0.008333332999999499}
    covariance_scale: [9.167397767158029, 10.230630813777266, 3.4274181697682637,
      9.167397767158029, 10.230630813777266, 3.4274181697682637]
    covariance_nis_reference: 0.2843998819116206
    covariance_nis_state_share: 0.1274748169903248
    ekf2_constraint_variance: [9.089063174102449e-10, 4.2799297434252377e-10]
- model: EKF2
  integrator: fwe
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x1 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [4.055302743141564e-10, 9.65124483077274e-08, 0.0022721839174007358, 45.91402728830001]
    velocity_noise_factors: [1.0, 1.0]
    alpha_rms_tuned_deg: 0.4446340523338418
    alpha_rms_widened_deg: 0.4446340523338418
    passes: 3
  S_f_ekf2: [4.055302743141564e-10, 9.65124483077274e-08, 0.0022721839174007358, 45.91402728830001]
  S_h: [7.019664458138744e-08, 4.170364895133022e-07]
  covariance_scale: [8.869046526014666, 1.0e-06, 1.5326123484461058, 8.869046526014666,
    1.0e-06, 1.5326123484461058]
  covariance_nis_reference: 0.06045392950220669
  covariance_nis_state_share: 0.0033116613525131532
  ekf2_constraint_variance: [4.727864372652042e-09, 7.142254856067456e-11]
  covariance_fit:
    model: EKF2
    integrator: fwe
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 68.58306525259019, eps_rms_um: 68.75946751285994,
      eps_dot_rms_um_s: 8.45118622210365, camera_eps_rms_um: 53.268670946976115, camera_raw_rms_um: 57.209990754179465,
      camera_noise_rms_um: 20.86700116538269}
    nis_mean_percentiles: {p5: 0.02548991848961398, p50: 0.06045392950220669, p95: 0.11815612420126069,
      p99: 0.15458464106800834}
    scale_notes: {q_x: ok, q_y: 'camera noise and floor alone explain the errors:
        lower bound', alpha: ok}
    iterations:
    - [0.0026998169013748158, 8.77681066626532, 1.0e-06, 1.4774630195105185]
    - [0.0032542557975402796, 8.860794199924165, 1.0e-06, 1.5276584308729044]
    - [0.0033068090808676407, 8.868351952329903, 1.0e-06, 1.5321952436088766]
    - [0.0033116613525131532, 8.869046526014666, 1.0e-06, 1.5326123484461058]
    calibration_run_unscaled:
      coverage_q_x: 0.17391304347826086
      coverage_q_y: 0.9960474308300395
      coverage_alpha: 0.7707509881422925
      nees_mean: 42.09329658656686
      nees_median: 34.034068743102786
      normalised_variance: [11.620842388725041, 0.4709285146495965, 2.9879260315607015]
      consistency_samples: 253
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9683794466403162
      coverage_q_y: 0.9960474308300395
      coverage_alpha: 0.9486166007905138
      nees_mean: 7.36812046865424
      nees_median: 4.7051284860433915
      normalised_variance: [0.999999999995033, 0.5233938324617563, 1.0000000000001288]
      consistency_samples: 253
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 1.0962947242767247, q_y_dot: 996180.7116010766, alpha_dot: 3.9025059177302257,
      camera_frame_s: 0.008333333000001275}
    covariance_scale: [8.869046526014666, 1.0e-06, 1.5326123484461058, 8.869046526014666,
      1.0e-06, 1.5326123484461058]
    covariance_nis_reference: 0.06045392950220669
    covariance_nis_state_share: 0.0033116613525131532
    ekf2_constraint_variance: [4.727864372652042e-09, 7.142254856067456e-11]
- model: EKF2
  integrator: rk4
  update_rate: 400.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x10 (q_x_dot), x10 (alpha_dot)
  widening:
    S_f: [3.803474842875097e-10, 1.1487632136129842e-08, 0.009947511737538118, 1779.014165077357]
    velocity_noise_factors: [10.0, 10.0]
    alpha_rms_tuned_deg: 0.40865127751913555
    alpha_rms_widened_deg: 0.39923761713429784
    passes: 5
  S_f_ekf2: [3.803474842875097e-10, 1.1487632136129842e-08, 0.009947511737538118,
    1779.014165077357]
  S_h: [4.712769234340788e-09, 8.609042181269782e-10]
  covariance_scale: [3.825008768626816, 5.076725994290154, 2.0345270099268427, 3.825008768626816,
    5.076725994290154, 2.0345270099268427]
  covariance_nis_reference: 0.9650416213435498
  covariance_nis_state_share: 0.6975847665374084
  ekf2_constraint_variance: [8.758283466444254e-10, 2.825359200302464e-10]
  covariance_fit:
    model: EKF2
    integrator: rk4
    update_rate_hz: 400.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 23.58244204933693, eps_rms_um: 29.5943972171157,
      eps_dot_rms_um_s: 16.80880483646135, camera_eps_rms_um: 48.74528482706652, camera_raw_rms_um: 53.1261959877485,
      camera_noise_rms_um: 21.12557472015431}
    nis_mean_percentiles: {p5: 0.6166092370696242, p50: 0.9650416213435498, p95: 3.672857763816383,
      p99: 3.785134614612265}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.3638859139571857, 3.7891737711151507, 5.059269980088547, 2.0044888720571956]
    - [0.6879839152600584, 3.824172632465667, 5.076315225623221, 2.033807815498153]
    - [0.6975847665374084, 3.825008768626816, 5.076725994290154, 2.0345270099268427]
    calibration_run_unscaled:
      coverage_q_x: 0.4731205825658599
      coverage_q_y: 0.5448704219318912
      coverage_alpha: 0.8207324908974084
      nees_mean: 9.003445516209666
      nees_median: 8.384773967729327
      normalised_variance: [4.010553264504059, 3.687868227730559, 2.0941317675172764]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9995716427500535
      coverage_q_y: 0.9850074962518741
      coverage_alpha: 0.9691582780038552
      nees_mean: 3.7942538492158087
      nees_median: 2.9885718752075965
      normalised_variance: [0.999999999999998, 1.0000000000000004, 0.9999999999976334]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.017019340066370587, q_y_dot: 0.013519904025589922,
      alpha_dot: 0.04353528689020758, camera_frame_s: 0.008333333000000387}
    covariance_scale: [3.825008768626816, 5.076725994290154, 2.0345270099268427, 3.825008768626816,
      5.076725994290154, 2.0345270099268427]
    covariance_nis_reference: 0.9650416213435498
    covariance_nis_state_share: 0.6975847665374084
    ekf2_constraint_variance: [8.758283466444254e-10, 2.825359200302464e-10]
- model: EKF2
  integrator: rk4
  update_rate: 1000.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x10 (q_x_dot), x100 (alpha_dot)
  widening:
    S_f: [7.288230064130611e-10, 1.2237233617880539e-08, 0.015362721616061194, 24152.848443590694]
    velocity_noise_factors: [10.0, 100.0]
    alpha_rms_tuned_deg: 0.4071371663471329
    alpha_rms_widened_deg: 0.4228751286103679
    passes: 6
  S_f_ekf2: [7.288230064130611e-10, 1.2237233617880539e-08, 0.015362721616061194,
    24152.848443590694]
  S_h: [1.1469540148361442e-08, 1.984462670140255e-09]
  covariance_scale: [1.0022931401458295, 1.3751205517260812, 0.647276557470093, 1.0022931401458295,
    1.3751205517260812, 0.647276557470093]
  covariance_nis_reference: 0.41523446923687124
  covariance_nis_state_share: 0.24261372341603474
  ekf2_constraint_variance: [8.758283466444254e-10, 2.825359200302464e-10]
  covariance_fit:
    model: EKF2
    integrator: rk4
    update_rate_hz: 1000.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 23.58244204933693, eps_rms_um: 29.5943972171157,
      eps_dot_rms_um_s: 16.80880483646135, camera_eps_rms_um: 48.74528482706652, camera_raw_rms_um: 53.1261959877485,
      camera_noise_rms_um: 21.12557472015431}
    nis_mean_percentiles: {p5: 0.2698312029860219, p50: 0.41523446923687124, p95: 1.6112230275708788,
      p99: 1.7208771113596975}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.3618746591398879, 1.0088718819496567, 1.3785403883231206, 0.6553582856326607]
    - [0.24512574061051845, 1.0024563961624358, 1.375204643629683, 0.6474713784192363]
    - [0.24261372341603474, 1.0022931401458295, 1.3751205517260812, 0.647276557470093]
    calibration_run_unscaled:
      coverage_q_x: 0.9884343542514457
      coverage_q_y: 0.9400299850074962
      coverage_alpha: 0.9884343542514457
      nees_mean: 5.023267192112649
      nees_median: 4.342318362188919
      normalised_variance: [1.0548836247883482, 1.3399809086267216, 0.7292698182464163]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9884343542514457
      coverage_q_y: 0.9764403512529449
      coverage_alpha: 0.9584493467551938
      nees_mean: 4.2182474565090935
      nees_median: 3.3644464041715856
      normalised_variance: [1.0000000000075622, 0.9999999999928014, 0.9999999999977573]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.05763389310274609, q_y_dot: 0.024931603114838014,
      alpha_dot: 0.05745163243633699, camera_frame_s: 0.008333333000000387}
    covariance_scale: [1.0022931401458295, 1.3751205517260812, 0.647276557470093,
      1.0022931401458295, 1.3751205517260812, 0.647276557470093]
    covariance_nis_reference: 0.41523446923687124
    covariance_nis_state_share: 0.24261372341603474
    ekf2_constraint_variance: [8.758283466444254e-10, 2.825359200302464e-10]
- model: EKF2
  integrator: rk4
  update_rate: 3200.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x10 (q_x_dot), x10 (alpha_dot)
  widening:
    S_f: [2.452769835249912e-07, 3.377856196761055e-08, 0.024037937529078967, 3373.290240564042]
    velocity_noise_factors: [10.0, 10.0]
    alpha_rms_tuned_deg: 0.38215199886243195
    alpha_rms_widened_deg: 0.3891644858758915
    passes: 5
  S_f_ekf2: [2.452769835249912e-07, 3.377856196761055e-08, 0.024037937529078967, 3373.290240564042]
  S_h: [4.2644045309007505e-08, 7.439413267666924e-09]
  covariance_scale: [1.6486340165162146, 2.0465330345757837, 0.8565454156416455, 1.6486340165162146,
    2.0465330345757837, 0.8565454156416455]
  covariance_nis_reference: 0.11321186327053102
  covariance_nis_state_share: 0.08414946263532638
  ekf2_constraint_variance: [9.089063174102449e-10, 4.2799297434252377e-10]
  covariance_fit:
    model: EKF2
    integrator: rk4
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 23.708481958339984, eps_rms_um: 30.148073195649584,
      eps_dot_rms_um_s: 20.687991065894334, camera_eps_rms_um: 46.61003075872506,
      camera_raw_rms_um: 51.17695572223695, camera_noise_rms_um: 21.132577449674812}
    nis_mean_percentiles: {p5: 0.058625952570013365, p50: 0.11321186327053102, p95: 0.4422781483424332,
      p99: 0.49454419749611367}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.08906973667267012, 1.6504370288159436, 2.047489218618435, 0.8583507681010539]
    - [0.08426496267149566, 1.6486774247845364, 2.0465560428408054, 0.8565887478637291]
    - [0.08414946263532638, 1.6486340165162146, 2.0465330345757837, 0.8565454156416455]
    calibration_run_unscaled:
      coverage_q_x: 0.9308066759388038
      coverage_q_y: 0.8404033379694019
      coverage_alpha: 0.9756606397774688
      nees_mean: 5.571298172350939
      nees_median: 5.022783094574994
      normalised_variance: [1.7342589758703773, 1.877249380298283, 0.9537294026694954]
      consistency_samples: 2876
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9989568845618915
      coverage_q_y: 0.9850486787204451
      coverage_alpha: 0.9631432545201669
      nees_mean: 3.6597672003554345
      nees_median: 2.98283555823612
      normalised_variance: [1.0000000000051539, 1.0000000000045044, 1.0000000000000138]
      consistency_samples: 2876
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.04501049430246829, q_y_dot: 0.02430069859901146, alpha_dot: 0.057043183398446794,
      camera_frame_s: 0.008333332999999499}
    covariance_scale: [1.6486340165162146, 2.0465330345757837, 0.8565454156416455,
      1.6486340165162146, 2.0465330345757837, 0.8565454156416455]
    covariance_nis_reference: 0.11321186327053102
    covariance_nis_state_share: 0.08414946263532638
    ekf2_constraint_variance: [9.089063174102449e-10, 4.2799297434252377e-10]
- model: EKF2
  integrator: rk4
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x1 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [1.2109987660203194e-05, 4.305040231967136e-07, 0.005503558745112908, 167.49637386705757]
    velocity_noise_factors: [1.0, 1.0]
    alpha_rms_tuned_deg: 0.47732132191369503
    alpha_rms_widened_deg: 0.47732132191369503
    passes: 3
  S_f_ekf2: [1.2109987660203194e-05, 4.305040231967136e-07, 0.005503558745112908,
    167.49637386705757]
  S_h: [6.231173567134035e-08, 2.3054717359647914e-07]
  covariance_scale: [0.22501424506207526, 1.0e-06, 0.4436160350536038, 0.22501424506207526,
    1.0e-06, 0.4436160350536038]
  covariance_nis_reference: 0.026302492479139343
  covariance_nis_state_share: 0.005313199504151343
  ekf2_constraint_variance: [4.727864372652042e-09, 7.142254856067456e-11]
  covariance_fit:
    model: EKF2
    integrator: rk4
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 68.58306525259019, eps_rms_um: 68.75946751285994,
      eps_dot_rms_um_s: 8.45118622210365, camera_eps_rms_um: 53.268670946976115, camera_raw_rms_um: 57.209990754179465,
      camera_noise_rms_um: 20.86700116538269}
    nis_mean_percentiles: {p5: 0.013809281912871771, p50: 0.026302492479139343, p95: 0.04675692435817675,
      p99: 0.05711725926419637}
    scale_notes: {q_x: ok, q_y: 'camera noise and floor alone explain the errors:
        lower bound', alpha: ok}
    iterations:
    - [0.007567675235045791, 0.22999092067771348, 1.0e-06, 0.4638597238434175]
    - [0.005636582882907296, 0.22582629694599846, 1.0e-06, 0.4470786521295576]
    - [0.005367731373565721, 0.22515391833449083, 1.0e-06, 0.44421642042330256]
    - [0.005321445216530188, 0.22503543815772173, 1.0e-06, 0.44370726410818495]
    - [0.005313199504151343, 0.22501424506207526, 1.0e-06, 0.4436160350536038]
    calibration_run_unscaled:
      coverage_q_x: 0.9920948616600791
      coverage_q_y: 0.9960474308300395
      coverage_alpha: 0.9920948616600791
      nees_mean: 2.996478961747575
      nees_median: 1.701419487579396
      normalised_variance: [0.26693511163230443, 0.35350000372165313, 0.5924618566685629]
      consistency_samples: 253
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9209486166007905
      coverage_q_y: 0.9920948616600791
      coverage_alpha: 0.9644268774703557
      nees_mean: 5.77828266625242
      nees_median: 2.6495085744672986
      normalised_variance: [1.0, 0.7135794348180375, 1.0000000000000007]
      consistency_samples: 253
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 33.16392188789402, q_y_dot: 2552935.5418662927, alpha_dot: 12.235951795192701,
      camera_frame_s: 0.008333333000001275}
    covariance_scale: [0.22501424506207526, 1.0e-06, 0.4436160350536038, 0.22501424506207526,
      1.0e-06, 0.4436160350536038]
    covariance_nis_reference: 0.026302492479139343
    covariance_nis_state_share: 0.005313199504151343
    ekf2_constraint_variance: [4.727864372652042e-09, 7.142254856067456e-11]
- model: EKF2
  integrator: rk45
  update_rate: 400.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x10 (q_x_dot), x100 (alpha_dot)
  widening:
    S_f: [3.803474842875097e-10, 1.1487632136129842e-08, 0.009947511737538118, 17790.14165077357]
    velocity_noise_factors: [10.0, 100.0]
    alpha_rms_tuned_deg: 0.40866313230664125
    alpha_rms_widened_deg: 0.4075592896684647
    passes: 6
  S_f_ekf2: [3.803474842875097e-10, 1.1487632136129842e-08, 0.009947511737538118,
    17790.14165077357]
  S_h: [4.712769234340788e-09, 8.609042181269782e-10]
  covariance_scale: [1.36693701588503, 1.887628567591752, 0.8885766699776128, 1.36693701588503,
    1.887628567591752, 0.8885766699776128]
  covariance_nis_reference: 0.6915528335628109
  covariance_nis_state_share: 0.41158562814674904
  ekf2_constraint_variance: [8.758283466444254e-10, 2.825359200302464e-10]
  covariance_fit:
    model: EKF2
    integrator: rk45
    update_rate_hz: 400.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 23.58244204933693, eps_rms_um: 29.5943972171157,
      eps_dot_rms_um_s: 16.80880483646135, camera_eps_rms_um: 48.74528482706652, camera_raw_rms_um: 53.1261959877485,
      camera_noise_rms_um: 21.12557472015431}
    nis_mean_percentiles: {p5: 0.3626962613369571, p50: 0.6915528335628109, p95: 3.5000826700649963,
      p99: 3.623466086739937}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.468714571304024, 1.3694851508181798, 1.8888311382960874, 0.8912448772436546]
    - [0.4127848141275823, 1.3669928857887312, 1.8876549255576325, 0.8886347095181202]
    - [0.41158562814674904, 1.36693701588503, 1.887628567591752, 0.8885766699776128]
    calibration_run_unscaled:
      coverage_q_x: 0.9620903833797387
      coverage_q_y: 0.8727778967659028
      coverage_alpha: 0.9715142428785607
      nees_mean: 5.912637293784261
      nees_median: 5.134562617960462
      normalised_variance: [1.4480559837039997, 1.7466926105313216, 0.9881316387699537]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9916470336260441
      coverage_q_y: 0.9805097451274363
      coverage_alpha: 0.9618762047547654
      nees_mean: 4.22796635015128
      nees_median: 3.361187738441714
      normalised_variance: [1.0000000000000018, 1.0000000000038938, 1.0000000000000129]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.02637963336333375, q_y_dot: 0.01223546159153416, alpha_dot: 0.029143212054596163,
      camera_frame_s: 0.008333333000000387}
    covariance_scale: [1.36693701588503, 1.887628567591752, 0.8885766699776128, 1.36693701588503,
      1.887628567591752, 0.8885766699776128]
    covariance_nis_reference: 0.6915528335628109
    covariance_nis_state_share: 0.41158562814674904
    ekf2_constraint_variance: [8.758283466444254e-10, 2.825359200302464e-10]
- model: EKF2
  integrator: rk45
  update_rate: 1000.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x10 (q_x_dot), x100 (alpha_dot)
  widening:
    S_f: [7.288230064130611e-10, 1.2237233617880539e-08, 0.015362721616061194, 24152.848443590694]
    velocity_noise_factors: [10.0, 100.0]
    alpha_rms_tuned_deg: 0.4071375852221168
    alpha_rms_widened_deg: 0.42287686816882447
    passes: 6
  S_f_ekf2: [7.288230064130611e-10, 1.2237233617880539e-08, 0.015362721616061194,
    24152.848443590694]
  S_h: [1.1469540148361442e-08, 1.984462670140255e-09]
  covariance_scale: [1.001946089850428, 1.374669710784752, 0.6469815282387668, 1.001946089850428,
    1.374669710784752, 0.6469815282387668]
  covariance_nis_reference: 0.41430652415129243
  covariance_nis_state_share: 0.242834753217959
  ekf2_constraint_variance: [8.758283466444254e-10, 2.825359200302464e-10]
  covariance_fit:
    model: EKF2
    integrator: rk45
    update_rate_hz: 1000.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 23.58244204933693, eps_rms_um: 29.5943972171157,
      eps_dot_rms_um_s: 16.80880483646135, camera_eps_rms_um: 48.74528482706652, camera_raw_rms_um: 53.1261959877485,
      camera_noise_rms_um: 21.12557472015431}
    nis_mean_percentiles: {p5: 0.2688732945658081, p50: 0.41430652415129243, p95: 1.6108476896151238,
      p99: 1.7204816645669094}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.36248637873991724, 1.0085446391216704, 1.3780993733257871, 0.6550811572806022]
    - [0.24535845632115136, 1.0021101342630592, 1.3747541974755055, 0.6471771168502891]
    - [0.242834753217959, 1.001946089850428, 1.374669710784752, 0.6469815282387668]
    calibration_run_unscaled:
      coverage_q_x: 0.9884343542514457
      coverage_q_y: 0.9400299850074962
      coverage_alpha: 0.9884343542514457
      nees_mean: 5.021068307866523
      nees_median: 4.342328804975051
      normalised_variance: [1.054563827697086, 1.339621018621704, 0.7289699342426945]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9884343542514457
      coverage_q_y: 0.9764403512529449
      coverage_alpha: 0.9584493467551938
      nees_mean: 4.217228231878103
      nees_median: 3.3624697689824026
      normalised_variance: [1.0000000000061326, 0.9999999999928436, 0.9999999999978687]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.05765908029620937, q_y_dot: 0.024681481464018926,
      alpha_dot: 0.0566863515929915, camera_frame_s: 0.008333333000000387}
    covariance_scale: [1.001946089850428, 1.374669710784752, 0.6469815282387668, 1.001946089850428,
      1.374669710784752, 0.6469815282387668]
    covariance_nis_reference: 0.41430652415129243
    covariance_nis_state_share: 0.242834753217959
    ekf2_constraint_variance: [8.758283466444254e-10, 2.825359200302464e-10]
- model: EKF2
  integrator: rk45
  update_rate: 3200.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x10 (q_x_dot), x10 (alpha_dot)
  widening:
    S_f: [2.452769835249912e-07, 3.377856196761055e-08, 0.024037937529078967, 3373.290240564042]
    velocity_noise_factors: [10.0, 10.0]
    alpha_rms_tuned_deg: 0.38215200124516735
    alpha_rms_widened_deg: 0.3891644797977717
    passes: 5
  S_f_ekf2: [2.452769835249912e-07, 3.377856196761055e-08, 0.024037937529078967, 3373.290240564042]
  S_h: [4.2644045309007505e-08, 7.439413267666924e-09]
  covariance_scale: [1.6486335386007884, 2.0465323499119314, 0.8565444109106842, 1.6486335386007884,
    2.0465323499119314, 0.8565444109106842]
  covariance_nis_reference: 0.1132115321304815
  covariance_nis_state_share: 0.08414970596542061
  ekf2_constraint_variance: [9.089063174102449e-10, 4.2799297434252377e-10]
  covariance_fit:
    model: EKF2
    integrator: rk45
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 23.708481958339984, eps_rms_um: 30.148073195649584,
      eps_dot_rms_um_s: 20.687991065894334, camera_eps_rms_um: 46.61003075872506,
      camera_raw_rms_um: 51.17695572223695, camera_noise_rms_um: 21.132577449674812}
    nis_mean_percentiles: {p5: 0.058625776717765234, p50: 0.1132115321304815, p95: 0.44227808753629927,
      p99: 0.4945441347297496}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.08907008871591737, 1.6504365881334389, 2.0474885534091296, 0.8583497985391759]
    - [0.08426520884999442, 1.6486769478987735, 2.0465553587155974, 0.8565877441074348]
    - [0.08414970596542061, 1.6486335386007884, 2.0465323499119314, 0.8565444109106842]
    calibration_run_unscaled:
      coverage_q_x: 0.9308066759388038
      coverage_q_y: 0.8404033379694019
      coverage_alpha: 0.9756606397774688
      nees_mean: 5.5712922778895955
      nees_median: 5.022776910938478
      normalised_variance: [1.7342585464424158, 1.8772488793043027, 0.953728386511765]
      consistency_samples: 2876
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9989568845618915
      coverage_q_y: 0.9850486787204451
      coverage_alpha: 0.9631432545201669
      nees_mean: 3.6597648378436793
      nees_median: 2.9828317244929705
      normalised_variance: [1.000000000005154, 1.000000000004504, 1.0000000000000155]
      consistency_samples: 2876
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.045010542085803955, q_y_dot: 0.024300565326842556,
      alpha_dot: 0.057042626329813544, camera_frame_s: 0.008333332999999499}
    covariance_scale: [1.6486335386007884, 2.0465323499119314, 0.8565444109106842,
      1.6486335386007884, 2.0465323499119314, 0.8565444109106842]
    covariance_nis_reference: 0.1132115321304815
    covariance_nis_state_share: 0.08414970596542061
    ekf2_constraint_variance: [9.089063174102449e-10, 4.2799297434252377e-10]
- model: EKF2
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x1 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [8.242907551445875e-06, 3.1916105017032573e-07, 0.0028949049990579807, 153.5558670043055]
    velocity_noise_factors: [1.0, 1.0]
    alpha_rms_tuned_deg: 0.4515700758446726
    alpha_rms_widened_deg: 0.4515700758446726
    passes: 3
  S_f_ekf2: [8.242907551445875e-06, 3.1916105017032573e-07, 0.0028949049990579807,
    153.5558670043055]
  S_h: [4.887696166845684e-08, 3.3015599926162574e-07]
  covariance_scale: [0.33028913274789024, 1.0e-06, 0.5459738238264267, 0.33028913274789024,
    1.0e-06, 0.5459738238264267]
  covariance_nis_reference: 0.03050109496387541
  covariance_nis_state_share: 0.0053748419226507214
  ekf2_constraint_variance: [4.727864372652042e-09, 7.142254856067456e-11]
  covariance_fit:
    model: EKF2
    integrator: rk45
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 68.58306525259019, eps_rms_um: 68.75946751285994,
      eps_dot_rms_um_s: 8.45118622210365, camera_eps_rms_um: 53.268670946976115, camera_raw_rms_um: 57.209990754179465,
      camera_noise_rms_um: 20.86700116538269}
    nis_mean_percentiles: {p5: 0.01549806500283255, p50: 0.03050109496387541, p95: 0.05675904407288893,
      p99: 0.07422103617593903}
    scale_notes: {q_x: ok, q_y: 'camera noise and floor alone explain the errors:
        lower bound', alpha: ok}
    iterations:
    - [0.007171896295623153, 0.3359452760162111, 1.0e-06, 0.5723130618009671]
    - [0.005739759649231279, 0.3315395420528317, 1.0e-06, 0.551938610501828]
    - [0.005454658652017467, 0.33056764881179435, 1.0e-06, 0.5473095938405178]
    - [0.00538995357662945, 0.3303420856771996, 1.0e-06, 0.5462281059534929]
    - [0.0053748419226507214, 0.33028913274789024, 1.0e-06, 0.5459738238264267]
    calibration_run_unscaled:
      coverage_q_x: 0.9881422924901185
      coverage_q_y: 0.9960474308300395
      coverage_alpha: 0.9762845849802372
      nees_mean: 3.6612146070125524
      nees_median: 2.1209359954911053
      normalised_variance: [0.3993940642921364, 0.4023484526596144, 0.7993264833258349]
      consistency_samples: 253
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9209486166007905
      coverage_q_y: 0.9881422924901185
      coverage_alpha: 0.9604743083003953
      nees_mean: 5.540255264381233
      nees_median: 2.5180588716791528
      normalised_variance: [0.9999999999999996, 0.704055714884427, 1.0000000000004106]
      consistency_samples: 253
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 24.063324023521933, q_y_dot: 2340495.0197326113, alpha_dot: 10.554770788850254,
      camera_frame_s: 0.008333333000001275}
    covariance_scale: [0.33028913274789024, 1.0e-06, 0.5459738238264267, 0.33028913274789024,
      1.0e-06, 0.5459738238264267]
    covariance_nis_reference: 0.03050109496387541
    covariance_nis_state_share: 0.0053748419226507214
    ekf2_constraint_variance: [4.727864372652042e-09, 7.142254856067456e-11]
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
    in the first 0.25 s with every start value tried (6400 recoveries in 6400 steps:
    covariance not positive definite)'}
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
  origin: tuned, velocity noise widened x10 (q_x_dot), x10 (alpha_dot)
  widening:
    S_f: [2.4670581952204432e-11, 2.7161226702868683e-09, 1.2900267874887302e-09,
      0.001872705227964189, 0.03602868555717656, 1.305712082494908]
    velocity_noise_factors: [10.0, 10.0]
    alpha_rms_tuned_deg: 1.066035704855888
    alpha_rms_widened_deg: 0.8928596109045861
    passes: 5
  S_f_ekf3: [2.4670581952204432e-11, 2.7161226702868683e-09, 1.2900267874887302e-09,
    0.001872705227964189, 0.03602868555717656, 1.305712082494908]
  S_h: [2.9796118823222645e-05, 1.4694910861387782e-10]
  covariance_scale: [335.70559771326674, 336.34590113606805, 138.6338930999938, 335.70559771326674,
    336.34590113606805, 138.6338930999938]
  covariance_nis_reference: 1.4023324176601741
  covariance_nis_state_share: 6.170824321950427
  covariance_fit:
    model: EKF3
    integrator: rk4
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.5310149995306955, p50: 1.4023324176601741, p95: 3.432526569892685,
      p99: 4.501089957799893}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.022037729999179183, 220.39713502622718, 178.29358504542606, 89.07387509200444]
    - [2.7111776079539176, 322.21170936215896, 318.63432490078225, 132.8662439641454]
    - [5.7722355212717655, 334.8323899715474, 335.2079235201197, 138.25725998108123]
    - [6.146553771877409, 335.6550998065644, 336.2801247119794, 138.61209802196382]
    - [6.170824321950427, 335.70559771326674, 336.34590113606805, 138.6338930999938]
    calibration_run_unscaled:
      coverage_q_x: 0.0
      coverage_q_y: 0.233201581027668
      coverage_alpha: 0.26877470355731226
      nees_mean: 339.12083953100966
      nees_median: 339.51626549121755
      normalised_variance: [312.6008305352959, 39.8141979888924, 25.37063420109773]
      consistency_samples: 253
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9960474308300395
      coverage_q_y: 1.0
      coverage_alpha: 0.9604743083003953
      nees_mean: 5.882177269438272
      nees_median: 4.186703226189784
      normalised_variance: [0.9999999999996859, 1.0000000000000007, 1.0]
      consistency_samples: 253
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.013977374702928955, q_y_dot: 0.01283450269063579,
      alpha_dot: 0.2822333323949613, camera_frame_s: 0.008333333000001275}
    covariance_scale: [335.70559771326674, 336.34590113606805, 138.6338930999938,
      335.70559771326674, 336.34590113606805, 138.6338930999938]
    covariance_nis_reference: 1.4023324176601741
    covariance_nis_state_share: 6.170824321950427
- model: EKF3
  integrator: rk45
  update_rate: 400.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x1 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [1.799712972361304e-10, 3.7459555706648395e-09, 3.3027455955488096e-08, 0.0374595557066484,
      0.00536800142031189, 1579.656366148182]
    velocity_noise_factors: [1.0, 10000.0]
    alpha_rms_tuned_deg: 0.42189500653729867
    alpha_rms_widened_deg: 0.42989497984220043
    passes: 6
  S_f_ekf3: [1.799712972361304e-10, 3.7459555706648395e-09, 3.3027455955488096e-08,
    0.0374595557066484, 0.00536800142031189, 1579.656366148182]
  S_h: [6.11521835822342e-09, 3.380024931668281e-09]
  covariance_scale: [26.247904902925303, 52.79268611635423, 4.5516291445848704, 26.247904902925303,
    52.79268611635423, 4.5516291445848704]
  covariance_nis_reference: 1.0436646549593243
  covariance_nis_state_share: 3.0948228144444867
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 400.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.38631288184966966, p50: 1.0436646549593243, p95: 1.7818279512372706,
      p99: 1.862924807677502}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.22698098714754128, 25.23863166563933, 52.08396099929808, 4.358848314797408]
    - [3.0254743350888744, 26.243672308637944, 52.79014582870814, 4.550806570703189]
    - [3.0948228144444867, 26.247904902925303, 52.79268611635423, 4.5516291445848704]
    calibration_run_unscaled:
      coverage_q_x: 0.18226600985221675
      coverage_q_y: 0.37052902120368386
      coverage_alpha: 0.577639751552795
      nees_mean: 40.6577940753239
      nees_median: 36.81784062520146
      normalised_variance: [26.108111698772703, 29.253952010874894, 3.9796870466579453]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9989291068751338
      coverage_alpha: 0.9877918183765261
      nees_mean: 3.014890224871804
      nees_median: 2.288307851317719
      normalised_variance: [0.9999999999999897, 0.999999999999994, 0.9999999999999811]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.006635771728768844, q_y_dot: -0.0032324085897603785,
      alpha_dot: 0.004276019721686505, camera_frame_s: 0.008333333000000387}
    covariance_scale: [26.247904902925303, 52.79268611635423, 4.5516291445848704,
      26.247904902925303, 52.79268611635423, 4.5516291445848704]
    covariance_nis_reference: 1.0436646549593243
    covariance_nis_state_share: 3.0948228144444867
- model: EKF3
  integrator: rk45
  update_rate: 1000.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x1 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [3.340088195502164e-10, 6.952120796260713e-09, 1.4535494447796534e-08, 0.028536358973010566,
      0.009962476490847404, 1109.7938391616756]
    velocity_noise_factors: [1.0, 10000.0]
    alpha_rms_tuned_deg: 0.3367106833015763
    alpha_rms_widened_deg: 0.3396491622222982
    passes: 6
  S_f_ekf3: [3.340088195502164e-10, 6.952120796260713e-09, 1.4535494447796534e-08,
    0.028536358973010566, 0.009962476490847404, 1109.7938391616756]
  S_h: [2.8373091938684488e-08, 5.152478193221716e-09]
  covariance_scale: [21.48751914713054, 40.99942481094267, 2.6450493007510136, 21.48751914713054,
    40.99942481094267, 2.6450493007510136]
  covariance_nis_reference: 0.3560158516538666
  covariance_nis_state_share: 1.0347375659752198
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 1000.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.19852953885567368, p50: 0.3560158516538666, p95: 0.8272817962186741,
      p99: 0.8743056755257183}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.10459473171375383, 20.7243860593292, 39.88221111346166, 2.444910954998814]
    - [0.9977407515335653, 21.478863215517887, 40.98542163666509, 2.6426461353318507]
    - [1.0347375659752198, 21.48751914713054, 40.99942481094267, 2.6450493007510136]
    calibration_run_unscaled:
      coverage_q_x: 0.28785607196401797
      coverage_q_y: 0.306703790961662
      coverage_alpha: 0.8089526665238809
      nees_mean: 36.01630707414711
      nees_median: 33.56273515963439
      normalised_variance: [21.500458060609727, 23.612159738109558, 2.4374343034645856]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9997858213750268
      coverage_q_y: 0.9985007496251874
      coverage_alpha: 0.9730134932533733
      nees_mean: 2.9761174384424307
      nees_median: 2.0590014173975475
      normalised_variance: [1.0000000000000038, 0.999999999999994, 0.9999999999999994]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.005881467363758459, q_y_dot: -0.004349665528102204,
      alpha_dot: 0.009857471778687772, camera_frame_s: 0.008333333000000387}
    covariance_scale: [21.48751914713054, 40.99942481094267, 2.6450493007510136, 21.48751914713054,
      40.99942481094267, 2.6450493007510136]
    covariance_nis_reference: 0.3560158516538666
    covariance_nis_state_share: 1.0347375659752198
- model: EKF3
  integrator: rk45
  update_rate: 3200.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x1 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [3.340088195502164e-10, 2.1984536284807257e-08, 1.4535494447796534e-08, 0.028536358973010566,
      0.009962476490847404, 1109.7938391616756]
    velocity_noise_factors: [1.0, 10000.0]
    alpha_rms_tuned_deg: 0.33890230001963173
    alpha_rms_widened_deg: 0.33719446280401666
    passes: 6
  S_f_ekf3: [3.340088195502164e-10, 2.1984536284807257e-08, 1.4535494447796534e-08,
    0.028536358973010566, 0.009962476490847404, 1109.7938391616756]
  S_h: [9.079389420379042e-08, 1.6487930218309503e-08]
  covariance_scale: [15.534363632132854, 24.833309289284582, 2.0525264726773225, 15.534363632132854,
    24.833309289284582, 2.0525264726773225]
  covariance_nis_reference: 0.09746898958666357
  covariance_nis_state_share: 0.2883670233690234
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.0485145114635684, p50: 0.09746898958666357, p95: 0.2556481498104128,
      p99: 0.2870568630313205}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.03927786634215007, 14.902852356963256, 24.356640841863946, 1.9539272034053767]
    - [0.28056454835093947, 15.52813627808147, 24.82838337071942, 2.0514533658874257]
    - [0.2883670233690234, 15.534363632132854, 24.833309289284582, 2.0525264726773225]
    calibration_run_unscaled:
      coverage_q_x: 0.2816411682892907
      coverage_q_y: 0.3998609179415855
      coverage_alpha: 0.85778859527121
      nees_mean: 28.78485027545048
      nees_median: 27.409720221407248
      normalised_variance: [15.698128490347917, 17.281060455287527, 1.9598748891343882]
      consistency_samples: 2876
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9989568845618915
      coverage_alpha: 0.9662726008344924
      nees_mean: 3.134511916834248
      nees_median: 2.1882017323497793
      normalised_variance: [0.999999999999837, 0.9999999999992597, 1.0]
      consistency_samples: 2876
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.006909678082474966, q_y_dot: -0.004972942710619695,
      alpha_dot: 0.015339648069018174, camera_frame_s: 0.008333332999999499}
    covariance_scale: [15.534363632132854, 24.833309289284582, 2.0525264726773225,
      15.534363632132854, 24.833309289284582, 2.0525264726773225]
    covariance_nis_reference: 0.09746898958666357
    covariance_nis_state_share: 0.2883670233690234
- model: EKF3
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x100 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [3.0041182247770733e-10, 8.850365032004553e-08, 3.930728954550177e-09, 0.9063307535680444,
      0.028266328848542202, 712.2447257280015]
    velocity_noise_factors: [100.0, 10000.0]
    alpha_rms_tuned_deg: 2.3214378959331046
    alpha_rms_widened_deg: 1.5740119263943388
    passes: 8
  S_f_ekf3: [3.0041182247770733e-10, 8.850365032004553e-08, 3.930728954550177e-09,
    0.9063307535680444, 0.028266328848542202, 712.2447257280015]
  S_h: [8.438517484284866e-06, 3.460495523421231e-08]
  covariance_scale: [1.8986048598502514, 3.2000724267045606, 1.3026801902300804, 1.8986048598502514,
    3.2000724267045606, 1.3026801902300804]
  covariance_nis_reference: 0.00891613481731096
  covariance_nis_state_share: 0.05381001951662887
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.0036713317530117488, p50: 0.00891613481731096, p95: 0.020329301212849222,
      p99: 0.02604340097000498}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.014476124047803095, 1.7967189386618942, 2.9971921583017553, 1.2257858232482888]
    - [0.049861957025706644, 1.8947459395145563, 3.192277733703556, 1.2997886018211688]
    - [0.053660423846887975, 1.89846768568717, 3.1997951816051353, 1.302577436740475]
    - [0.05381001951662887, 1.8986048598502514, 3.2000724267045606, 1.3026801902300804]
    calibration_run_unscaled:
      coverage_q_x: 0.924901185770751
      coverage_q_y: 0.6363636363636364
      coverage_alpha: 0.9525691699604744
      nees_mean: 13.972251886700494
      nees_median: 8.998261830350051
      normalised_variance: [1.954910079840093, 3.168202219160067, 1.3356770595427503]
      consistency_samples: 253
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9920948616600791
      coverage_q_y: 0.9920948616600791
      coverage_alpha: 0.9683794466403162
      nees_mean: 7.1492425882028
      nees_median: 4.477386958814593
      normalised_variance: [0.9999999999920849, 0.9999999999998068, 1.0000000000002878]
      consistency_samples: 253
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.03871355022696558, q_y_dot: 0.05088744464771153, alpha_dot: 0.13564237388607567,
      camera_frame_s: 0.008333333000001275}
    covariance_scale: [1.8986048598502514, 3.2000724267045606, 1.3026801902300804,
      1.8986048598502514, 3.2000724267045606, 1.3026801902300804]
    covariance_nis_reference: 0.00891613481731096
    covariance_nis_state_share: 0.05381001951662887
- model: EKF3
  integrator: rosenbrock
  update_rate: 400.0
  diverged: false
  origin: tuned, velocity noise widened x1 (q_x_dot), x1000 (alpha_dot)
  widening:
    S_f: [4.030725096856147e-11, 8.355703232205537e-10, 3.763421301664865e-09, 0.004486863169071053,
      0.0022001708691929255, 2421.4821720632644]
    velocity_noise_factors: [1.0, 1000.0]
    alpha_rms_tuned_deg: 0.37181137968360967
    alpha_rms_widened_deg: 0.3752187642064001
    passes: 6
  S_f_ekf3: [4.030725096856147e-11, 8.355703232205537e-10, 3.763421301664865e-09,
    0.004486863169071053, 0.0022001708691929255, 2421.4821720632644]
  S_h: [8.280667388807903e-10, 1.6215228604731974e-10]
  covariance_scale: [148.48246468012368, 241.7220320985409, 21.038618730462375, 148.48246468012368,
    241.7220320985409, 21.038618730462375]
  covariance_nis_reference: 7.3155365092551685
  covariance_nis_state_share: 27.55099114478395
  covariance_fit:
    model: EKF3
    integrator: rosenbrock
    update_rate_hz: 400.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 2.9831060831506564, p50: 7.3155365092551685, p95: 13.260561251171334,
      p99: 13.663696019609878}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.48797993759060126, 130.27502692682728, 236.5290916897628, 19.034763992182395]
    - [26.09247023024799, 148.355662291583, 241.6910175392995, 21.025384637837373]
    - [27.55099114478395, 148.48246468012368, 241.7220320985409, 21.038618730462375]
    calibration_run_unscaled:
      coverage_q_x: 0.04219318911972585
      coverage_q_y: 0.27072178196615976
      coverage_alpha: 0.4249303919468837
      nees_mean: 155.02028670159413
      nees_median: 158.319332833223
      normalised_variance: [139.45620899277327, 41.57234598451396, 10.1861797948245]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9974298565003212
      coverage_q_y: 0.9982865710002142
      coverage_alpha: 0.9713000642535875
      nees_mean: 2.3423944876239395
      nees_median: 1.8376018113731796
      normalised_variance: [0.9999999999847012, 1.0000000000190483, 1.0000000000003817]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.021206334316976227, q_y_dot: 0.020038920319797073,
      alpha_dot: 0.006262751094645443, camera_frame_s: 0.008333333000000387}
    covariance_scale: [148.48246468012368, 241.7220320985409, 21.038618730462375,
      148.48246468012368, 241.7220320985409, 21.038618730462375]
    covariance_nis_reference: 7.3155365092551685
    covariance_nis_state_share: 27.55099114478395
- model: EKF3
  integrator: rosenbrock
  update_rate: 1000.0
  diverged: false
  origin: tuned, velocity noise widened x1 (q_x_dot), x100 (alpha_dot)
  widening:
    S_f: [3.532725525953111e-11, 2.1654216597535557e-08, 2.8077618397386438e-09, 0.006282936566717715,
      0.0026351740094569622, 74.4154640138617]
    velocity_noise_factors: [1.0, 100.0]
    alpha_rms_tuned_deg: 0.37317659236998957
    alpha_rms_widened_deg: 0.3678580620283679
    passes: 5
  S_f_ekf3: [3.532725525953111e-11, 2.1654216597535557e-08, 2.8077618397386438e-09,
    0.006282936566717715, 0.0026351740094569622, 74.4154640138617]
  S_h: [1.750814922582018e-09, 3.3053330201800033e-10]
  covariance_scale: [44.02746504925613, 74.88601692981207, 12.244823334905847, 44.02746504925613,
    74.88601692981207, 12.244823334905847]
  covariance_nis_reference: 5.024043730875777
  covariance_nis_state_share: 8.770839014057923
  covariance_fit:
    model: EKF3
    integrator: rosenbrock
    update_rate_hz: 1000.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 2.604383227712251, p50: 5.024043730875777, p95: 11.59789984493689,
      p99: 12.272707803021975}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.22530354961409457, 42.25569085233034, 73.28831813334311, 11.39832875801345]
    - [8.54717671117904, 44.01567638057785, 74.87353839158031, 12.238069015038699]
    - [8.770839014057923, 44.02746504925613, 74.88601692981207, 12.244823334905847]
    calibration_run_unscaled:
      coverage_q_x: 0.201327907474834
      coverage_q_y: 0.3313343328335832
      coverage_alpha: 0.476975797815378
      nees_mean: 61.52496042286307
      nees_median: 57.73938659713066
      normalised_variance: [43.65722631070629, 33.41806697275032, 7.58375596884631]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9987149282501606
      coverage_alpha: 0.975583636753052
      nees_mean: 2.836323424144517
      nees_median: 2.2532605415880558
      normalised_variance: [1.0000000000000009, 0.9999999999999998, 0.9999999999982068]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.06358945133209719, q_y_dot: 0.0020209341094138715,
      alpha_dot: 0.17796162185275075, camera_frame_s: 0.008333333000000387}
    covariance_scale: [44.02746504925613, 74.88601692981207, 12.244823334905847, 44.02746504925613,
      74.88601692981207, 12.244823334905847]
    covariance_nis_reference: 5.024043730875777
    covariance_nis_state_share: 8.770839014057923
- model: EKF3
  integrator: rosenbrock
  update_rate: 3200.0
  diverged: false
  origin: tuned, velocity noise widened x1 (q_x_dot), x100 (alpha_dot)
  widening:
    S_f: [5.552313909912638e-11, 2.264557560088404e-08, 3.074111044136534e-09, 0.005725284250894974,
      0.0015108033135601672, 64.64835867483967]
    velocity_noise_factors: [1.0, 100.0]
    alpha_rms_tuned_deg: 0.3639186951282785
    alpha_rms_widened_deg: 0.357071429659927
    passes: 5
  S_f_ekf3: [5.552313909912638e-11, 2.264557560088404e-08, 3.074111044136534e-09,
    0.005725284250894974, 0.0015108033135601672, 64.64835867483967]
  S_h: [6.456364198705407e-09, 9.526545468301136e-10]
  covariance_scale: [47.55543389914321, 74.99915736807363, 11.860182884080436, 47.55543389914321,
    74.99915736807363, 11.860182884080436]
  covariance_nis_reference: 1.3456218634839587
  covariance_nis_state_share: 3.306888571632765
  covariance_fit:
    model: EKF3
    integrator: rosenbrock
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.6587949264567224, p50: 1.3456218634839587, p95: 3.7470862389243065,
      p99: 4.218798305434219}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.08132133656525763, 45.02496007141988, 71.94878354682415, 10.89391305663714]
    - [3.1710613634607516, 47.5352278765347, 74.96904348929866, 11.849026359065908]
    - [3.306888571632765, 47.55543389914321, 74.99915736807363, 11.860182884080436]
    calibration_run_unscaled:
      coverage_q_x: 0.21001390820584145
      coverage_q_y: 0.2868567454798331
      coverage_alpha: 0.4773991655076495
      nees_mean: 66.05982978775158
      nees_median: 67.13378986923661
      normalised_variance: [47.04600495914246, 33.64675011019445, 7.36461719004326]
      consistency_samples: 2876
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9993045897079277
      coverage_alpha: 0.971835883171071
      nees_mean: 2.862748183407391
      nees_median: 2.223648777991554
      normalised_variance: [0.9999999999999056, 0.9999999999999982, 0.9999999999980637]
      consistency_samples: 2876
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.06388771311738045, q_y_dot: 0.00039370675324427654,
      alpha_dot: 0.2131048524289733, camera_frame_s: 0.008333332999999499}
    covariance_scale: [47.55543389914321, 74.99915736807363, 11.860182884080436, 47.55543389914321,
      74.99915736807363, 11.860182884080436]
    covariance_nis_reference: 1.3456218634839587
    covariance_nis_state_share: 3.306888571632765
- model: EKF3
  integrator: rosenbrock
  update_rate: 25600.0
  diverged: false
  origin: tuned, velocity noise widened x100 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [4.593581828251515e-11, 4.186275424355985e-08, 4.253697580197435e-09, 0.16332188370809184,
      0.001298064644584104, 5714.408802294139]
    velocity_noise_factors: [100.0, 10000.0]
    alpha_rms_tuned_deg: 2.3330910727905736
    alpha_rms_widened_deg: 1.1123421559717905
    passes: 8
  S_f_ekf3: [4.593581828251515e-11, 4.186275424355985e-08, 4.253697580197435e-09,
    0.16332188370809184, 0.001298064644584104, 5714.408802294139]
  S_h: [5.595628325867731e-07, 2.0100990982006733e-09]
  covariance_scale: [9.419149093062222, 14.629310774806578, 5.3049642581255, 9.419149093062222,
    14.629310774806578, 5.3049642581255]
  covariance_nis_reference: 0.05633693435558236
  covariance_nis_state_share: 1.3057810169321078
  covariance_fit:
    model: EKF3
    integrator: rosenbrock
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.021824159301131536, p50: 0.05633693435558236, p95: 0.12152791131435021,
      p99: 0.16195298405537828}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.03990700971812277, 8.292611218771391, 12.586050831435104, 4.673834263650636]
    - [1.08051408081647, 9.404373938161468, 14.605472347640491, 5.296693637589619]
    - [1.3035326930955835, 9.419025842029932, 14.629112359611453, 5.304895264950861]
    - [1.3057810169321078, 9.419149093062222, 14.629310774806578, 5.3049642581255]
    calibration_run_unscaled:
      coverage_q_x: 0.2727272727272727
      coverage_q_y: 0.4743083003952569
      coverage_alpha: 0.5731225296442688
      nees_mean: 26.802290288878968
      nees_median: 21.87924585218319
      normalised_variance: [9.476297667829517, 11.231425579348244, 4.954454715169807]
      consistency_samples: 253
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9841897233201581
      coverage_alpha: 0.9762845849802372
      nees_mean: 7.9513432960804336
      nees_median: 3.94325760209883
      normalised_variance: [0.9999999999932659, 1.0000000000000115, 1.0000000000000002]
      consistency_samples: 253
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.040035108759534824, q_y_dot: 0.04454850495813875,
      alpha_dot: 0.14229201887752094, camera_frame_s: 0.008333333000001275}
    covariance_scale: [9.419149093062222, 14.629310774806578, 5.3049642581255, 9.419149093062222,
      14.629310774806578, 5.3049642581255]
    covariance_nis_reference: 0.05633693435558236
    covariance_nis_state_share: 1.3057810169321078
