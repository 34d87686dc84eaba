# The noise the pose estimators run, per configuration (calibrate step 6), read by the
# pose_estimator node and by evaluate. S_f [SI^2/s], S_h [m^2]; origin says how it was made.
# diverged: refused by the node unless allow_unstable.
calibration: {bag: sine, bag_sha256: 9d889664fa2ee1ad442739dbef32fa22206ab896c5882167b9c17a2525f55432,
  date: '2026-12-24T23:11:41+00:00', platform_file: platform_identified.yaml, noise_tuning_sha256: 8b29da0de159a55ca97a3ebe38fcc9f8578980e1b6206cf852b1d589cac4b4f6}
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
    S_f: [2.452769835249912e-07, 3.377856196761055e-08, 0.024037937529078967, 3373.2902405640416]
    velocity_noise_factors: [10.0, 10.0]
    alpha_rms_tuned_deg: 0.3821519988624321
    alpha_rms_widened_deg: 0.3891644858758912
    passes: 5
  S_f_ekf2: [2.452769835249912e-07, 3.377856196761055e-08, 0.024037937529078967, 3373.2902405640416]
  S_h: [4.2644045309007505e-08, 7.439413267666924e-09]
  covariance_scale: [1.6486340165162157, 2.0465330345757855, 0.856545415641646, 1.6486340165162157,
    2.0465330345757855, 0.856545415641646]
  covariance_nis_reference: 0.11321186327053166
  covariance_nis_state_share: 0.08414946263532642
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
    nis_mean_percentiles: {p5: 0.058625952570011824, p50: 0.11321186327053166, p95: 0.4422781483424318,
      p99: 0.49454419749611483}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.08906973667267011, 1.6504370288159445, 2.0474892186184364, 0.8583507681010546]
    - [0.0842649626714957, 1.6486774247845373, 2.0465560428408067, 0.8565887478637297]
    - [0.08414946263532642, 1.6486340165162157, 2.0465330345757855, 0.856545415641646]
    calibration_run_unscaled:
      coverage_q_x: 0.9308066759388038
      coverage_q_y: 0.8404033379694019
      coverage_alpha: 0.9756606397774688
      nees_mean: 5.571298172350937
      nees_median: 5.022783094574933
      normalised_variance: [1.7342589758703755, 1.8772493802982837, 0.9537294026694941]
      consistency_samples: 2876
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9989568845618915
      coverage_q_y: 0.9850486787204451
      coverage_alpha: 0.9631432545201669
      nees_mean: 3.659767200355435
      nees_median: 2.9828355582361046
      normalised_variance: [1.0000000000051545, 1.0000000000045033, 1.0000000000000149]
      consistency_samples: 2876
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.045010494302468396, q_y_dot: 0.024300698599011503,
      alpha_dot: 0.05704318339844686, camera_frame_s: 0.008333332999999499}
    covariance_scale: [1.6486340165162157, 2.0465330345757855, 0.856545415641646,
      1.6486340165162157, 2.0465330345757855, 0.856545415641646]
    covariance_nis_reference: 0.11321186327053166
    covariance_nis_state_share: 0.08414946263532642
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
    S_f: [2.452769835249912e-07, 3.377856196761055e-08, 0.024037937529078967, 3373.2902405640416]
    velocity_noise_factors: [10.0, 10.0]
    alpha_rms_tuned_deg: 0.38215200124516713
    alpha_rms_widened_deg: 0.3891644797977716
    passes: 5
  S_f_ekf2: [2.452769835249912e-07, 3.377856196761055e-08, 0.024037937529078967, 3373.2902405640416]
  S_h: [4.2644045309007505e-08, 7.439413267666924e-09]
  covariance_scale: [1.648633538600789, 2.0465323499119314, 0.8565444109106839, 1.648633538600789,
    2.0465323499119314, 0.8565444109106839]
  covariance_nis_reference: 0.1132115321304815
  covariance_nis_state_share: 0.08414970596542058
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
    nis_mean_percentiles: {p5: 0.05862577671776616, p50: 0.1132115321304815, p95: 0.44227808753630027,
      p99: 0.49454413472974784}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.08907008871591734, 1.6504365881334389, 2.0474885534091287, 0.8583497985391755]
    - [0.08426520884999439, 1.6486769478987735, 2.0465553587155965, 0.8565877441074348]
    - [0.08414970596542058, 1.648633538600789, 2.0465323499119314, 0.8565444109106839]
    calibration_run_unscaled:
      coverage_q_x: 0.9308066759388038
      coverage_q_y: 0.8404033379694019
      coverage_alpha: 0.9756606397774688
      nees_mean: 5.5712922778895955
      nees_median: 5.0227769109385445
      normalised_variance: [1.734258546442414, 1.8772488793043058, 0.9537283865117646]
      consistency_samples: 2876
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9989568845618915
      coverage_q_y: 0.9850486787204451
      coverage_alpha: 0.9631432545201669
      nees_mean: 3.6597648378436785
      nees_median: 2.982831724493062
      normalised_variance: [1.0000000000051539, 1.0000000000045042, 1.0000000000000155]
      consistency_samples: 2876
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.04501054208580395, q_y_dot: 0.024300565326842563,
      alpha_dot: 0.05704262632981352, camera_frame_s: 0.008333332999999499}
    covariance_scale: [1.648633538600789, 2.0465323499119314, 0.8565444109106839,
      1.648633538600789, 2.0465323499119314, 0.8565444109106839]
    covariance_nis_reference: 0.1132115321304815
    covariance_nis_state_share: 0.08414970596542058
    ekf2_constraint_variance: [9.089063174102449e-10, 4.2799297434252377e-10]
- model: EKF2
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x1 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [1.2109987660203194e-05, 4.305040231967136e-07, 0.005503558745112908, 167.49637386705757]
    velocity_noise_factors: [1.0, 1.0]
    alpha_rms_tuned_deg: 0.4773213219080909
    alpha_rms_widened_deg: 0.4773213219080909
    passes: 3
  S_f_ekf2: [1.2109987660203194e-05, 4.305040231967136e-07, 0.005503558745112908,
    167.49637386705757]
  S_h: [6.231173567134035e-08, 2.3054717359647914e-07]
  covariance_scale: [0.22501424505600234, 1.0e-06, 0.44361603507888586, 0.22501424505600234,
    1.0e-06, 0.44361603507888586]
  covariance_nis_reference: 0.026302492479081403
  covariance_nis_state_share: 0.005313199504893087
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
    nis_mean_percentiles: {p5: 0.013809281912834025, p50: 0.026302492479081403, p95: 0.04675692435783874,
      p99: 0.057117259263502834}
    scale_notes: {q_x: ok, q_y: 'camera noise and floor alone explain the errors:
        lower bound', alpha: ok}
    iterations:
    - [0.007567675235371402, 0.22999092067006816, 1.0e-06, 0.4638597238623419]
    - [0.005636582883563104, 0.22582629693957965, 1.0e-06, 0.4470786521533312]
    - [0.005367731374286592, 0.2251539183283412, 1.0e-06, 0.44421642044824733]
    - [0.0053214452172678514, 0.22503543815163474, 1.0e-06, 0.44370726413340533]
    - [0.005313199504893087, 0.22501424505600234, 1.0e-06, 0.44361603507888586]
    calibration_run_unscaled:
      coverage_q_x: 0.9920948616600791
      coverage_q_y: 0.9960474308300395
      coverage_alpha: 0.9920948616600791
      nees_mean: 2.996478961642886
      nees_median: 1.7014194875848252
      normalised_variance: [0.266935111621643, 0.35350000372858265, 0.5924618566817155]
      consistency_samples: 253
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9209486166007905
      coverage_q_y: 0.9920948616600791
      coverage_alpha: 0.9644268774703557
      nees_mean: 5.778282666115266
      nees_median: 2.6495085745168114
      normalised_variance: [1.0, 0.7135794348318474, 1.0000000000000002]
      consistency_samples: 253
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 33.16392189066627, q_y_dot: 2552935.541964421, alpha_dot: 12.235951794042505,
      camera_frame_s: 0.008333333000001275}
    covariance_scale: [0.22501424505600234, 1.0e-06, 0.44361603507888586, 0.22501424505600234,
      1.0e-06, 0.44361603507888586]
    covariance_nis_reference: 0.026302492479081403
    covariance_nis_state_share: 0.005313199504893087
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
    S_f: [1.1184349225863305e-10, 1.1436359508093823e-08, 2.2648209322486406e-08,
      0.01138874385787919, 0.005722221318346062, 3480.3019056702406]
    velocity_noise_factors: [1.0, 10000.0]
    alpha_rms_tuned_deg: 0.3391902132576581
    alpha_rms_widened_deg: 0.33094582015984025
    passes: 6
  S_f_ekf3: [1.1184349225863305e-10, 1.1436359508093823e-08, 2.2648209322486406e-08,
    0.01138874385787919, 0.005722221318346062, 3480.3019056702406]
  S_h: [8.571795169261224e-09, 1.058076934241213e-09]
  covariance_scale: [23.271692205011277, 37.629485960467264, 2.8900135078582263, 23.271692205011277,
    37.629485960467264, 2.8900135078582263]
  covariance_nis_reference: 1.063219284328818
  covariance_nis_state_share: 2.6948340443677696
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 400.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.5360738709392313, p50: 1.063219284328818, p95: 2.7231790639039666,
      p99: 2.9117567213355104}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.35041854831026736, 20.968310781105316, 37.32267001176753, 2.6342733634402125]
    - [2.598563857993034, 23.23494606354012, 37.62515366298277, 2.88601329804347]
    - [2.6930808062270932, 23.27103945309774, 37.62940911128925, 2.8899424714633746]
    - [2.6948340443677696, 23.271692205011277, 37.629485960467264, 2.8900135078582263]
    calibration_run_unscaled:
      coverage_q_x: 0.05697151424287856
      coverage_q_y: 0.4013707431998287
      coverage_alpha: 0.7823945170272006
      nees_mean: 38.40742748950162
      nees_median: 37.047504915859236
      normalised_variance: [24.36576058895907, 20.789181959580816, 2.6667656424911783]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9955022488755623
      coverage_alpha: 0.9646605268794174
      nees_mean: 2.961947031212714
      nees_median: 2.161837963787824
      normalised_variance: [1.0, 0.9999999999999979, 1.0000000000000009]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.015521197071445352, q_y_dot: 0.0027091257846254247,
      alpha_dot: 0.026580149994089277, camera_frame_s: 0.008333333000000387}
    covariance_scale: [23.271692205011277, 37.629485960467264, 2.8900135078582263,
      23.271692205011277, 37.629485960467264, 2.8900135078582263]
    covariance_nis_reference: 1.063219284328818
    covariance_nis_state_share: 2.6948340443677696
- model: EKF3
  integrator: rk45
  update_rate: 1000.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x1 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [2.7837847707070744e-10, 1.5273719223708022e-07, 1.1740320768093883e-08,
      0.028765549081344096, 0.01638751769555471, 279.889362416127]
    velocity_noise_factors: [1.0, 10000.0]
    alpha_rms_tuned_deg: 0.3492524604041367
    alpha_rms_widened_deg: 0.34188706115699263
    passes: 6
  S_f_ekf3: [2.7837847707070744e-10, 1.5273719223708022e-07, 1.1740320768093883e-08,
    0.028765549081344096, 0.01638751769555471, 279.889362416127]
  S_h: [1.4524214666512209e-08, 1.7459134901698318e-09]
  covariance_scale: [7.272095633213037, 12.373648612304049, 1.8486441343734683, 7.272095633213037,
    12.373648612304049, 1.8486441343734683]
  covariance_nis_reference: 0.7504338928442107
  covariance_nis_state_share: 1.4478251179729056
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 1000.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.4386951560265936, p50: 0.7504338928442107, p95: 1.8741914139030553,
      p99: 1.9958523901952172}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.22265688826935073, 7.104083678684403, 12.121535496791832, 1.716596620784285]
    - [1.4078346098835326, 7.26998056616322, 12.369924436326809, 1.8467642895689833]
    - [1.4472446764927784, 7.272065529613627, 12.373595502059452, 1.8486173424955388]
    - [1.4478251179729056, 7.272095633213037, 12.373648612304049, 1.8486441343734683]
    calibration_run_unscaled:
      coverage_q_x: 0.3955879203255515
      coverage_q_y: 0.4457057185692868
      coverage_alpha: 0.8697793960162776
      nees_mean: 19.259764280001693
      nees_median: 16.577671968209852
      normalised_variance: [7.351099083888651, 10.267528037084105, 1.8335023129303818]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9985007496251874
      coverage_alpha: 0.9702291711287213
      nees_mean: 2.854812740772947
      nees_median: 2.2214596664709374
      normalised_variance: [0.9999999999986454, 1.000000000012986, 1.0000000000000004]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.05616568235221631, q_y_dot: 0.0019613385756158327,
      alpha_dot: 0.2647614207961889, camera_frame_s: 0.008333333000000387}
    covariance_scale: [7.272095633213037, 12.373648612304049, 1.8486441343734683,
      7.272095633213037, 12.373648612304049, 1.8486441343734683]
    covariance_nis_reference: 0.7504338928442107
    covariance_nis_state_share: 1.4478251179729056
- model: EKF3
  integrator: rk45
  update_rate: 3200.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x1 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [6.225145103864147e-10, 1.7607774600924621e-07, 2.625389761318697e-08, 0.03207664061013922,
      0.036646035505488075, 40.64435324368289]
    velocity_noise_factors: [1.0, 10000.0]
    alpha_rms_tuned_deg: 0.3598973193729949
    alpha_rms_widened_deg: 0.35877814654989704
    passes: 6
  S_f_ekf3: [6.225145103864147e-10, 1.7607774600924621e-07, 2.625389761318697e-08,
    0.03207664061013922, 0.036646035505488075, 40.64435324368289]
  S_h: [3.7070176806000015e-08, 4.745103391091539e-09]
  covariance_scale: [8.03442075826802, 12.77826644712078, 2.1173591913204772, 8.03442075826802,
    12.77826644712078, 2.1173591913204772]
  covariance_nis_reference: 0.24637294350304018
  covariance_nis_state_share: 0.6511379731692999
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.12278384443407785, p50: 0.24637294350304018, p95: 0.7098552306356865,
      p99: 0.8007967475583235}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.08849263922839277, 7.886847125625727, 12.348719904983527, 1.984538903626663]
    - [0.6322488975219525, 8.032977210146191, 12.772431868580831, 2.1155868715089623]
    - [0.6511379731692999, 8.03442075826802, 12.77826644712078, 2.1173591913204772]
    calibration_run_unscaled:
      coverage_q_x: 0.38873435326842837
      coverage_q_y: 0.4252433936022253
      coverage_alpha: 0.8390125173852573
      nees_mean: 19.92720972628231
      nees_median: 17.1351153917148
      normalised_variance: [8.067656820524064, 10.862365023117894, 2.0593570373007473]
      consistency_samples: 2876
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9993045897079277
      coverage_alpha: 0.9704450625869263
      nees_mean: 2.6661121022992376
      nees_median: 2.129084517086397
      normalised_variance: [0.9999999999966812, 0.9999999999772466, 1.0000000000000002]
      consistency_samples: 2876
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.08697943854852583, q_y_dot: 0.0020897088216665456,
      alpha_dot: 0.35416180568008776, camera_frame_s: 0.008333332999999499}
    covariance_scale: [8.03442075826802, 12.77826644712078, 2.1173591913204772, 8.03442075826802,
      12.77826644712078, 2.1173591913204772]
    covariance_nis_reference: 0.24637294350304018
    covariance_nis_state_share: 0.6511379731692999
- model: EKF3
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x100 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [6.834118889018893e-10, 7.686617563180326e-08, 7.231923006219844e-08, 0.6367266833314156,
      0.015187893259151531, 157.14929642400625]
    velocity_noise_factors: [100.0, 10000.0]
    alpha_rms_tuned_deg: 3.0378807565568655
    alpha_rms_widened_deg: 1.6904856711395913
    passes: 8
  S_f_ekf3: [6.834118889018893e-10, 7.686617563180326e-08, 7.231923006219844e-08,
    0.6367266833314156, 0.015187893259151531, 157.14929642400625]
  S_h: [1.903361308951921e-06, 1.9643685075326398e-08]
  covariance_scale: [3.4468031073374554, 6.707023736612915, 2.6479581880518004, 3.4468031073374554,
    6.707023736612915, 2.6479581880518004]
  covariance_nis_reference: 0.016619162247684754
  covariance_nis_state_share: 0.1593162261969906
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.007192647733725587, p50: 0.016619162247684754, p95: 0.036522383792040855,
      p99: 0.04560303547159726}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.015352398010785554, 3.1183773444176692, 5.932391820752684, 2.3648923110045486]
    - [0.13839953857676254, 3.438241832872104, 6.686098828991884, 2.640587104757033]
    - [0.1587364520208483, 3.446593761080155, 6.706511551857333, 2.6477779759838644]
    - [0.1593162261969906, 3.4468031073374554, 6.707023736612915, 2.6479581880518004]
    calibration_run_unscaled:
      coverage_q_x: 0.5533596837944664
      coverage_q_y: 0.5652173913043478
      coverage_alpha: 0.782608695652174
      nees_mean: 20.384930504561694
      nees_median: 12.13602751490749
      normalised_variance: [3.5076488546135645, 6.28855226489576, 2.6388879377429104]
      consistency_samples: 253
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9920948616600791
      coverage_q_y: 0.9881422924901185
      coverage_alpha: 0.9802371541501976
      nees_mean: 6.582942384098798
      nees_median: 4.046238511807025
      normalised_variance: [0.9999999999999193, 0.9999999999993926, 0.9999999999999992]
      consistency_samples: 253
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.042668130185953765, q_y_dot: 0.03391489710519732,
      alpha_dot: 0.13061713214142878, camera_frame_s: 0.008333333000001275}
    covariance_scale: [3.4468031073374554, 6.707023736612915, 2.6479581880518004,
      3.4468031073374554, 6.707023736612915, 2.6479581880518004]
    covariance_nis_reference: 0.016619162247684754
    covariance_nis_state_share: 0.1593162261969906
- {model: EKF3, integrator: rosenbrock, update_rate: 400.0, diverged: true, message: 'diverges
    in the first 0.25 s with every start value tried (24 recoveries in 100 steps:
    covariance not positive definite)'}
- model: EKF3
  integrator: rosenbrock
  update_rate: 1000.0
  diverged: false
  origin: tuned, velocity noise widened x1 (q_x_dot), x10 (alpha_dot)
  widening:
    S_f: [1.3509854417103752e-08, 5.456978276739012e-07, 2.4365462876042383e-06, 0.11070217111385572,
      1.1051798810714066, 1285.4232004456699]
    velocity_noise_factors: [1.0, 10.0]
    alpha_rms_tuned_deg: 0.35476906478835557
    alpha_rms_widened_deg: 0.3495005745405812
    passes: 4
  S_f_ekf3: [1.3509854417103752e-08, 5.456978276739012e-07, 2.4365462876042383e-06,
    0.11070217111385572, 1.1051798810714066, 1285.4232004456699]
  S_h: [4.148769406215971e-08, 6.064005411512605e-09]
  covariance_scale: [2.0051719669104195, 3.364181675169208, 0.5294409990061485, 2.0051719669104195,
    3.364181675169208, 0.5294409990061485]
  covariance_nis_reference: 0.23179176010198832
  covariance_nis_state_share: 0.41921056398871187
  covariance_fit:
    model: EKF3
    integrator: rosenbrock
    update_rate_hz: 1000.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.12870854584061397, p50: 0.23179176010198832, p95: 0.5562808061563591,
      p99: 0.5903345699536456}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.2385329288116871, 1.9904781187757208, 3.3500729707539194, 0.5209447174471203]
    - [0.41689885574711505, 2.0050412753923403, 3.3640517505163072, 0.5293638554844743]
    - [0.41921056398871187, 2.0051719669104195, 3.364181675169208, 0.5294409990061485]
    calibration_run_unscaled:
      coverage_q_x: 0.8539301777682587
      coverage_q_y: 0.566288284429214
      coverage_alpha: 0.9976440351252945
      nees_mean: 7.545416250458272
      nees_median: 6.63616442002137
      normalised_variance: [2.03778573467099, 3.2302487899990595, 0.5666494523598785]
      consistency_samples: 4669
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9987149282501606
      coverage_alpha: 0.971728421503534
      nees_mean: 2.8569969011065353
      nees_median: 2.239541473153796
      normalised_variance: [0.999999999999813, 0.9999999999937105, 1.0000000000000027]
      consistency_samples: 4669
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.06493042985975334, q_y_dot: 0.001981491220307262,
      alpha_dot: 0.24088674131290588, camera_frame_s: 0.008333333000000387}
    covariance_scale: [2.0051719669104195, 3.364181675169208, 0.5294409990061485,
      2.0051719669104195, 3.364181675169208, 0.5294409990061485]
    covariance_nis_reference: 0.23179176010198832
    covariance_nis_state_share: 0.41921056398871187
- model: EKF3
  integrator: rosenbrock
  update_rate: 3200.0
  diverged: false
  origin: tuned, velocity noise widened x1 (q_x_dot), x1000 (alpha_dot)
  widening:
    S_f: [4.471267387524546e-09, 1.16956241747361e-05, 4.169916660665617e-07, 1.43195963511173,
      2.224839832012992, 113572.89473119652]
    velocity_noise_factors: [1.0, 1000.0]
    alpha_rms_tuned_deg: 0.3361306000083447
    alpha_rms_widened_deg: 0.3240143446531798
    passes: 5
  S_f_ekf3: [4.471267387524546e-09, 1.16956241747361e-05, 4.169916660665617e-07, 1.43195963511173,
    2.224839832012992, 113572.89473119652]
  S_h: [1.157344021527833e-05, 1.2873790824214462e-06]
  covariance_scale: [0.08484839492761531, 0.12229700350183269, 0.012363277507396521,
    0.08484839492761531, 0.12229700350183269, 0.012363277507396521]
  covariance_nis_reference: 0.0008735610030981863
  covariance_nis_state_share: 0.002827719302307927
  covariance_fit:
    model: EKF3
    integrator: rosenbrock
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.0004732569931776783, p50: 0.0008735610030981863,
      p95: 0.002480241586899377, p99: 0.002797309131865187}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.058148599635826415, 0.08691171955603402, 0.12324898916821707, 0.012848220255757907]
    - [0.0028403325042214923, 0.08485570832785307, 0.12230026397014715, 0.012364933073628006]
    - [0.002827719302307927, 0.08484839492761531, 0.12229700350183269, 0.012363277507396521]
    calibration_run_unscaled:
      coverage_q_x: 1.0
      coverage_q_y: 1.0
      coverage_alpha: 1.0
      nees_mean: 0.3760129300178777
      nees_median: 0.3372106333389381
      normalised_variance: [0.0871015983841545, 0.1265904172740401, 0.013900294624327236]
      consistency_samples: 2876
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9993045897079277
      coverage_alpha: 0.9641863699582753
      nees_mean: 2.925984060978716
      nees_median: 2.2704329392977325
      normalised_variance: [0.9999999999999594, 0.9999999999999984, 1.0000000000000002]
      consistency_samples: 2876
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.01184544275575278, q_y_dot: -0.0021158057090752145,
      alpha_dot: 0.06722171800838907, camera_frame_s: 0.008333332999999499}
    covariance_scale: [0.08484839492761531, 0.12229700350183269, 0.012363277507396521,
      0.08484839492761531, 0.12229700350183269, 0.012363277507396521]
    covariance_nis_reference: 0.0008735610030981863
    covariance_nis_state_share: 0.002827719302307927
- model: EKF3
  integrator: rosenbrock
  update_rate: 25600.0
  diverged: false
  origin: tuned, velocity noise widened x10 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [4.212121067056079e-08, 5.000659866925419e-06, 8.270895614535177e-08, 3.255288836423497,
      0.4106393211150326, 264.29720731710154]
    velocity_noise_factors: [10.0, 1.0]
    alpha_rms_tuned_deg: 2.540241618278152
    alpha_rms_widened_deg: 2.4440594460860434
    passes: 4
  S_f_ekf3: [4.212121067056079e-08, 5.000659866925419e-06, 8.270895614535177e-08,
    3.255288836423497, 0.4106393211150326, 264.29720731710154]
  S_h: [0.005700160523101836, 4.578522167355434e-06]
  covariance_scale: [0.17990274988004318, 0.1716834864616094, 0.03756446838451936,
    0.17990274988004318, 0.1716834864616094, 0.03756446838451936]
  covariance_nis_reference: 8.272280414121798e-05
  covariance_nis_state_share: 0.0003576031271940775
  covariance_fit:
    model: EKF3
    integrator: rosenbrock
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 3.0018668730572026e-05, p50: 8.272280414121798e-05,
      p95: 0.00020042609947957673, p99: 0.00026037996424349834}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.0064959606552981615, 0.18739036925132227, 0.17855236508023192, 0.039218271736809515]
    - [0.00037153698628248803, 0.18015498433276494, 0.1719162681542174, 0.03762025737886264]
    - [0.0003580629755236567, 0.17991133753175545, 0.17169141301586568, 0.03756636784673703]
    - [0.0003576031271940775, 0.17990274988004318, 0.1716834864616094, 0.03756446838451936]
    calibration_run_unscaled:
      coverage_q_x: 1.0
      coverage_q_y: 1.0
      coverage_alpha: 1.0
      nees_mean: 0.984732027529093
      nees_median: 0.7292516122867974
      normalised_variance: [0.18797353452032145, 0.18292979424386313, 0.040837301381339425]
      consistency_samples: 253
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 1.0
      coverage_q_y: 0.9960474308300395
      coverage_alpha: 0.9644268774703557
      nees_mean: 4.097914293916262
      nees_median: 3.122092469619721
      normalised_variance: [1.0000000000000002, 0.9999999999999977, 0.9999999999892462]
      consistency_samples: 253
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.007759498695256778, q_y_dot: 0.022563380033290448,
      alpha_dot: 0.03326711757975362, camera_frame_s: 0.008333333000001275}
    covariance_scale: [0.17990274988004318, 0.1716834864616094, 0.03756446838451936,
      0.17990274988004318, 0.1716834864616094, 0.03756446838451936]
    covariance_nis_reference: 8.272280414121798e-05
    covariance_nis_state_share: 0.0003576031271940775
