# The noise the pose estimators run, per configuration (calibrate step 6), read by the
# pose_estimator node and by evaluate. S_f [SI^2/s], S_h [m^2]; origin says how it was made.
# diverged: refused by the node unless allow_unstable.
calibration: {bag: sine, bag_sha256: ab3b37704e7b61959aa628064ac8ffd95ede664d0702cb0427879068f35dc7f8,
  date: '2026-12-15T10:59:37+00:00', platform_file: platform_identified.yaml, noise_tuning_sha256: d36872341f9767cf0927fffe449a815cd160b8d88a4fbbd122324e24ade835b6}
configurations:
- {model: EKF2, integrator: fwe, update_rate: 400.0, diverged: true, ekf2_d_y: 0.0,
  message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
    in 100 steps: covariance not positive definite)'}
- {model: EKF2, integrator: fwe, update_rate: 1000.0, diverged: true, ekf2_d_y: 0.0,
  message: 'diverges in the first 0.25 s with every start value tried (125 recoveries
    in 250 steps: covariance not positive definite)'}
- model: EKF2
  integrator: fwe
  update_rate: 3200.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x10 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [4.5022804649911945e-08, 3.167604413907986e-05, 0.022611474382575932, 637.7409196006128]
    velocity_noise_factors: [10.0, 1.0]
    alpha_rms_tuned_deg: 0.18032701881913568
    alpha_rms_widened_deg: 0.18219464040116484
    passes: 4
  S_f_ekf2: [4.5022804649911945e-08, 3.167604413907986e-05, 0.022611474382575932,
    637.7409196006128]
  S_h: [3.346378029018755e-08, 6.146059699242626e-08]
  covariance_scale: [0.12472044168592891, 0.13746321502289557, 0.1809605529555039,
    0.12472044168592891, 0.13746321502289557, 0.1809605529555039]
  covariance_nis_reference: 0.0270839382006386
  covariance_nis_state_share: 0.007025676121727708
  ekf2_constraint_variance: [3.1430768959197086e-11, 1.8512187426994246e-11]
  covariance_fit:
    model: EKF2
    integrator: fwe
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 3.423057580604083, eps_rms_um: 5.606315096317464,
      eps_dot_rms_um_s: 4.302579159875417, camera_eps_rms_um: 7.177564257123797, camera_raw_rms_um: 21.803682399501625,
      camera_noise_rms_um: 20.5884224143861}
    nis_mean_percentiles: {p5: 0.019383351759651297, p50: 0.0270839382006386, p95: 0.03761879415080593,
      p99: 0.04264462361242147}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.033606567951026844, 0.13476482577365323, 0.15072926906811865, 0.19592237610489044]
    - [0.007609041621126408, 0.12537994707899164, 0.13844995375278887, 0.18200494544670245]
    - [0.007064547044189154, 0.12476641013289849, 0.13753252359142673, 0.18103362002515966]
    - [0.007025676121727708, 0.12472044168592891, 0.13746321502289557, 0.1809605529555039]
    calibration_run_unscaled:
      coverage_q_x: 1.0
      coverage_q_y: 0.9993055555555556
      coverage_alpha: 0.9996527777777777
      nees_mean: 1.4698774689401937
      nees_median: 0.9666560780023439
      normalised_variance: [0.14222629092155772, 0.298854529965643, 0.25068871895423966]
      consistency_samples: 2880
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9392361111111112
      coverage_q_y: 0.9486111111111111
      coverage_alpha: 0.9527777777777777
      nees_mean: 2.8750440663026016
      nees_median: 2.106144449449178
      normalised_variance: [0.9999999999999992, 1.0000000000000013, 0.9999999999999962]
      consistency_samples: 2880
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.38313297664986606, q_y_dot: 0.2852257336183516, alpha_dot: 0.14289909069526896,
      camera_frame_s: 0.008333332999999499}
    covariance_scale: [0.12472044168592891, 0.13746321502289557, 0.1809605529555039,
      0.12472044168592891, 0.13746321502289557, 0.1809605529555039]
    covariance_nis_reference: 0.0270839382006386
    covariance_nis_state_share: 0.007025676121727708
    ekf2_constraint_variance: [3.1430768959197086e-11, 1.8512187426994246e-11]
- model: EKF2
  integrator: fwe
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x100 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [3.875811489965269e-08, 2.515087015962649e-05, 0.7633124238426796, 1384.677607573839]
    velocity_noise_factors: [100.0, 1.0]
    alpha_rms_tuned_deg: 0.5225948294828799
    alpha_rms_widened_deg: 0.4755222896857635
    passes: 5
  S_f_ekf2: [3.875811489965269e-08, 2.515087015962649e-05, 0.7633124238426796, 1384.677607573839]
  S_h: [3.9693202918220997e-07, 1.4420316319658022e-07]
  covariance_scale: [0.05343565788358309, 0.0578100430711535, 0.12205268749788706,
    0.05343565788358309, 0.0578100430711535, 0.12205268749788706]
  covariance_nis_reference: 0.004460599747118405
  covariance_nis_state_share: 0.0022206935621151037
  ekf2_constraint_variance: [4.061501131299174e-11, 7.59323914557007e-11]
  covariance_fit:
    model: EKF2
    integrator: fwe
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 4.002304944228948, eps_rms_um: 6.372990766743017,
      eps_dot_rms_um_s: 8.71391940837765, camera_eps_rms_um: null, camera_raw_rms_um: 20.096317529883724,
      camera_noise_rms_um: 20.456541483453798}
    nis_mean_percentiles: {p5: 0.002035551957109132, p50: 0.004460599747118405, p95: 0.009652385852970046,
      p99: 0.012182865215422452}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.00905665024371793, 0.06000601762711379, 0.06607419547280398, 0.13444926423611217]
    - [0.002412759950950123, 0.053851439137500665, 0.058403241475558344, 0.12288373761861557]
    - [0.0022333516194155763, 0.053464105952327895, 0.05785095985954702, 0.12210977558543185]
    - [0.0022206935621151037, 0.05343565788358309, 0.0578100430711535, 0.12205268749788706]
    calibration_run_unscaled:
      coverage_q_x: 1.0
      coverage_q_y: 1.0
      coverage_alpha: 1.0
      nees_mean: 1.352147370282005
      nees_median: 0.9523502895562564
      normalised_variance: [0.0659086749738424, 0.12292199472603839, 0.15819353404687683]
      consistency_samples: 254
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9488188976377953
      coverage_q_y: 0.9566929133858267
      coverage_alpha: 0.952755905511811
      nees_mean: 2.964817738477084
      nees_median: 2.3818398640348186
      normalised_variance: [1.0000000000048974, 1.0000000000000009, 0.9999999999999989]
      consistency_samples: 254
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.2788068564856131, q_y_dot: 0.3539866193312804, alpha_dot: 0.26190192984824445,
      camera_frame_s: 0.008333333000001275}
    covariance_scale: [0.05343565788358309, 0.0578100430711535, 0.12205268749788706,
      0.05343565788358309, 0.0578100430711535, 0.12205268749788706]
    covariance_nis_reference: 0.004460599747118405
    covariance_nis_state_share: 0.0022206935621151037
    ekf2_constraint_variance: [4.061501131299174e-11, 7.59323914557007e-11]
- model: EKF2
  integrator: rk4
  update_rate: 400.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x100 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [2.16184151155923e-10, 1.2275991113961718e-08, 0.07660290987332559, 157.0021922131896]
    velocity_noise_factors: [100.0, 1.0]
    alpha_rms_tuned_deg: 0.24158637968010932
    alpha_rms_widened_deg: 0.24448540943655073
    passes: 5
  S_f_ekf2: [2.16184151155923e-10, 1.2275991113961718e-08, 0.07660290987332559, 157.0021922131896]
  S_h: [1.4320379642028831e-09, 2.2655923199357887e-09]
  covariance_scale: [0.1991809635316857, 0.2359309081187636, 0.41077747763471173,
    0.1991809635316857, 0.2359309081187636, 0.41077747763471173]
  covariance_nis_reference: 0.6967421896820627
  covariance_nis_state_share: 0.1715022329243197
  ekf2_constraint_variance: [3.114349536075164e-11, 1.4386815174973101e-11]
  covariance_fit:
    model: EKF2
    integrator: rk4
    update_rate_hz: 400.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 3.5580920413962756, eps_rms_um: 5.580635748797053,
      eps_dot_rms_um_s: 3.792995541122228, camera_eps_rms_um: 7.494716312652628, camera_raw_rms_um: 21.922445323832385,
      camera_noise_rms_um: 20.60152509813968}
    nis_mean_percentiles: {p5: 0.5626078283780397, p50: 0.6967421896820627, p95: 0.8552637740289915,
      p99: 0.9399970150744077}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.2506806019349149, 0.2003162177639804, 0.2380374862023234, 0.4139405008118655]
    - [0.17297299095268764, 0.19920875466260882, 0.23598361774660018, 0.4108555991893535]
    - [0.1715022329243197, 0.1991809635316857, 0.2359309081187636, 0.41077747763471173]
    calibration_run_unscaled:
      coverage_q_x: 1.0
      coverage_q_y: 0.9978618772717553
      coverage_alpha: 0.9950823177250374
      nees_mean: 2.061912807898651
      nees_median: 1.4876674000641756
      normalised_variance: [0.20605218220692784, 0.3660553451051466, 0.47792847185611104]
      consistency_samples: 4677
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9546717981612145
      coverage_q_y: 0.9550994227068633
      coverage_alpha: 0.9510369895231986
      nees_mean: 3.069505072188974
      nees_median: 2.3926405152620056
      normalised_variance: [0.9999999999996132, 0.999999999999999, 1.0000000000003846]
      consistency_samples: 4677
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.31291523602200366, q_y_dot: 0.3666563699837368, alpha_dot: 0.2997840359645649,
      camera_frame_s: 0.008333333000000387}
    covariance_scale: [0.1991809635316857, 0.2359309081187636, 0.41077747763471173,
      0.1991809635316857, 0.2359309081187636, 0.41077747763471173]
    covariance_nis_reference: 0.6967421896820627
    covariance_nis_state_share: 0.1715022329243197
    ekf2_constraint_variance: [3.114349536075164e-11, 1.4386815174973101e-11]
- model: EKF2
  integrator: rk4
  update_rate: 1000.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x10 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [2.404500527199749e-10, 1.8969103498564882e-08, 0.007313134973763891, 177.0708318936576]
    velocity_noise_factors: [10.0, 1.0]
    alpha_rms_tuned_deg: 0.19579232264015142
    alpha_rms_widened_deg: 0.19427706749438495
    passes: 4
  S_f_ekf2: [2.404500527199749e-10, 1.8969103498564882e-08, 0.007313134973763891,
    177.0708318936576]
  S_h: [4.022243245213764e-09, 5.496400640141255e-09]
  covariance_scale: [0.33817007438373836, 0.40810267005442974, 0.5047874056177708,
    0.33817007438373836, 0.40810267005442974, 0.5047874056177708]
  covariance_nis_reference: 0.33222466340875556
  covariance_nis_state_share: 0.053730090798533046
  ekf2_constraint_variance: [3.114349536075164e-11, 1.4386815174973101e-11]
  covariance_fit:
    model: EKF2
    integrator: rk4
    update_rate_hz: 1000.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 3.5580920413962756, eps_rms_um: 5.580635748797053,
      eps_dot_rms_um_s: 3.792995541122228, camera_eps_rms_um: 7.494716312652628, camera_raw_rms_um: 21.922445323832385,
      camera_noise_rms_um: 20.60152509813968}
    nis_mean_percentiles: {p5: 0.2705946282217086, p50: 0.33222466340875556, p95: 0.41018705255239013,
      p99: 0.4548458938437608}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.09113015496715018, 0.3445938408395094, 0.4187429896794381, 0.5152733049129603]
    - [0.054880115989352704, 0.33844229783273655, 0.4085803838897805, 0.5052405414558367]
    - [0.05377807778952229, 0.33818156844956304, 0.40812289052675665, 0.5048065548739095]
    - [0.053730090798533046, 0.33817007438373836, 0.40810267005442974, 0.5047874056177708]
    calibration_run_unscaled:
      coverage_q_x: 0.992088945905495
      coverage_q_y: 0.9848193286294633
      coverage_alpha: 0.9843917040838144
      nees_mean: 2.1118058958567
      nees_median: 1.5660426385942368
      normalised_variance: [0.36814699317792565, 0.6385913264113215, 0.621759410064065]
      consistency_samples: 4677
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9480436177036562
      coverage_q_y: 0.9510369895231986
      coverage_alpha: 0.9525336754329699
      nees_mean: 2.960043871229575
      nees_median: 2.1863452325051345
      normalised_variance: [1.0000000000221017, 0.9999999999999206, 1.0]
      consistency_samples: 4677
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.47582014881310486, q_y_dot: 0.35287427838237195, alpha_dot: 0.1742341328369169,
      camera_frame_s: 0.008333333000000387}
    covariance_scale: [0.33817007438373836, 0.40810267005442974, 0.5047874056177708,
      0.33817007438373836, 0.40810267005442974, 0.5047874056177708]
    covariance_nis_reference: 0.33222466340875556
    covariance_nis_state_share: 0.053730090798533046
    ekf2_constraint_variance: [3.114349536075164e-11, 1.4386815174973101e-11]
- model: EKF2
  integrator: rk4
  update_rate: 3200.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x10 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [1.9645780741776208e-10, 2.3324550351122362e-08, 0.007763727907038406, 199.0831931086976]
    velocity_noise_factors: [10.0, 1.0]
    alpha_rms_tuned_deg: 0.17318157384683946
    alpha_rms_widened_deg: 0.17444560080501093
    passes: 4
  S_f_ekf2: [1.9645780741776208e-10, 2.3324550351122362e-08, 0.007763727907038406,
    199.0831931086976]
  S_h: [1.3720109257153968e-08, 1.8874868841370316e-08]
  covariance_scale: [0.3631649660393789, 0.3925010727206128, 0.491288336818616, 0.3631649660393789,
    0.3925010727206128, 0.491288336818616]
  covariance_nis_reference: 0.07518642218678014
  covariance_nis_state_share: 0.017086870627612823
  ekf2_constraint_variance: [3.1430768959197086e-11, 1.8512187426994246e-11]
  covariance_fit:
    model: EKF2
    integrator: rk4
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 3.423057580604083, eps_rms_um: 5.606315096317464,
      eps_dot_rms_um_s: 4.302579159875417, camera_eps_rms_um: 7.177564257123797, camera_raw_rms_um: 21.803682399501625,
      camera_noise_rms_um: 20.5884224143861}
    nis_mean_percentiles: {p5: 0.05439847533141923, p50: 0.07518642218678014, p95: 0.10430364430909447,
      p99: 0.11920527303632737}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.030923848669565848, 0.3780664298052883, 0.4123382039502262, 0.5122368715248634]
    - [0.01782162457148923, 0.36428913987512535, 0.3940832780758901, 0.4929113826569191]
    - [0.017140368119986798, 0.36324870087541217, 0.3926194117310426, 0.49140946981708583]
    - [0.017086870627612823, 0.3631649660393789, 0.3925010727206128, 0.491288336818616]
    calibration_run_unscaled:
      coverage_q_x: 0.9916666666666667
      coverage_q_y: 0.984375
      coverage_alpha: 0.9815972222222222
      nees_mean: 2.0782953977054275
      nees_median: 1.5482783680477574
      normalised_variance: [0.41897684022143317, 0.6421862926972843, 0.6262905018203168]
      consistency_samples: 2880
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9381944444444444
      coverage_q_y: 0.9475694444444445
      coverage_alpha: 0.9479166666666666
      nees_mean: 2.873049539005537
      nees_median: 2.1133230619599725
      normalised_variance: [1.0000000000021603, 1.0000000000000016, 0.99999999998252]
      consistency_samples: 2880
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.40646107975579165, q_y_dot: 0.3065624852415872, alpha_dot: 0.15703828694832317,
      camera_frame_s: 0.008333332999999499}
    covariance_scale: [0.3631649660393789, 0.3925010727206128, 0.491288336818616,
      0.3631649660393789, 0.3925010727206128, 0.491288336818616]
    covariance_nis_reference: 0.07518642218678014
    covariance_nis_state_share: 0.017086870627612823
    ekf2_constraint_variance: [3.1430768959197086e-11, 1.8512187426994246e-11]
- model: EKF2
  integrator: rk4
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  origin: tuned, velocity noise widened x10 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [3.5575974889836964e-10, 1.3230783744668208e-08, 0.12429678088478154, 124.74316681733765]
    velocity_noise_factors: [10.0, 1.0]
    alpha_rms_tuned_deg: 0.35827933400542195
    alpha_rms_widened_deg: 0.3574159515963943
    passes: 4
  S_f_ekf2: [3.5575974889836964e-10, 1.3230783744668208e-08, 0.12429678088478154,
    124.74316681733765]
  S_h: [1.6021887382232484e-07, 5.596338439030918e-08]
  covariance_scale: [0.2515466173944943, 0.2632442757440067, 0.47875242028221937,
    0.2515466173944943, 0.2632442757440067, 0.47875242028221937]
  covariance_nis_reference: 0.012171813762183197
  covariance_nis_state_share: 0.004969073392162604
  ekf2_constraint_variance: [4.061501131299174e-11, 7.59323914557007e-11]
  covariance_fit:
    model: EKF2
    integrator: rk4
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 4.002304944228948, eps_rms_um: 6.372990766743017,
      eps_dot_rms_um_s: 8.71391940837765, camera_eps_rms_um: null, camera_raw_rms_um: 20.096317529883724,
      camera_noise_rms_um: 20.456541483453798}
    nis_mean_percentiles: {p5: 0.00548758759285187, p50: 0.012171813762183197, p95: 0.02645882849555778,
      p99: 0.03343708634282779}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.006358179967361136, 0.25609981289129097, 0.2707782397613855, 0.48742529726724937]
    - [0.0050586712087714, 0.2518750094439562, 0.2638024793950788, 0.4793845565288856]
    - [0.004975222686832099, 0.251569331676523, 0.26328296068154294, 0.4787961768136643]
    - [0.004969073392162604, 0.2515466173944943, 0.2632442757440067, 0.47875242028221937]
    calibration_run_unscaled:
      coverage_q_x: 1.0
      coverage_q_y: 0.9960629921259843
      coverage_alpha: 0.9921259842519685
      nees_mean: 2.1241162277825056
      nees_median: 1.7199902231663107
      normalised_variance: [0.300463679798386, 0.45802404616432274, 0.591478781243705]
      consistency_samples: 254
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9566929133858267
      coverage_q_y: 0.9409448818897638
      coverage_alpha: 0.9488188976377953
      nees_mean: 2.876150911143303
      nees_median: 2.2055684663135287
      normalised_variance: [1.0, 0.9999999999999997, 1.0000000000000007]
      consistency_samples: 254
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.2853806135634178, q_y_dot: 0.26855736037306405, alpha_dot: 0.24207090186581398,
      camera_frame_s: 0.008333333000001275}
    covariance_scale: [0.2515466173944943, 0.2632442757440067, 0.47875242028221937,
      0.2515466173944943, 0.2632442757440067, 0.47875242028221937]
    covariance_nis_reference: 0.012171813762183197
    covariance_nis_state_share: 0.004969073392162604
    ekf2_constraint_variance: [4.061501131299174e-11, 7.59323914557007e-11]
- model: EKF2
  integrator: rk45
  update_rate: 400.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x100 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [2.1544346900318779e-10, 2.1544346900318866e-08, 0.021544346900318822, 100.0]
    velocity_noise_factors: [100.0, 1.0]
    alpha_rms_tuned_deg: 0.25223555011568666
    alpha_rms_widened_deg: 0.24125226391970267
    passes: 5
  S_f_ekf2: [2.1544346900318779e-10, 2.1544346900318866e-08, 0.021544346900318822,
    100.0]
  S_h: [1.8514462157614194e-09, 1.8514462157614194e-09]
  covariance_scale: [0.2741564698877171, 0.3270861121579579, 0.49180033283456404,
    0.2741564698877171, 0.3270861121579579, 0.49180033283456404]
  covariance_nis_reference: 0.6895872172747952
  covariance_nis_state_share: 0.13339173939031695
  ekf2_constraint_variance: [3.114349536075164e-11, 1.4386815174973101e-11]
  covariance_fit:
    model: EKF2
    integrator: rk45
    update_rate_hz: 400.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 3.5580920413962756, eps_rms_um: 5.580635748797053,
      eps_dot_rms_um_s: 3.792995541122228, camera_eps_rms_um: 7.494716312652628, camera_raw_rms_um: 21.922445323832385,
      camera_noise_rms_um: 20.60152509813968}
    nis_mean_percentiles: {p5: 0.5612382592416999, p50: 0.6895872172747952, p95: 0.8526706270258704,
      p99: 0.9164377979211962}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.19829256216162452, 0.27602498316817614, 0.33132922822424654, 0.49690507174307436]
    - [0.1349597549371253, 0.2742156396664221, 0.32722444539730605, 0.491963947667074]
    - [0.13339173939031695, 0.2741564698877171, 0.3270861121579579, 0.49180033283456404]
    calibration_run_unscaled:
      coverage_q_x: 0.9987171263630532
      coverage_q_y: 0.9918751336326705
      coverage_alpha: 0.9867436390848835
      nees_mean: 2.1447531256940215
      nees_median: 1.5642536125677897
      normalised_variance: [0.2863429451233583, 0.5230773255886288, 0.5842227621781353]
      consistency_samples: 4677
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9518922386144965
      coverage_q_y: 0.9527474877057943
      coverage_alpha: 0.9531751122514432
      nees_mean: 3.042542733015255
      nees_median: 2.343125514166765
      normalised_variance: [0.9999999999987331, 1.0000000000000009, 1.0000000000138438]
      consistency_samples: 4677
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.5147143761589793, q_y_dot: 0.44089993875696215, alpha_dot: 0.26243840465467494,
      camera_frame_s: 0.008333333000000387}
    covariance_scale: [0.2741564698877171, 0.3270861121579579, 0.49180033283456404,
      0.2741564698877171, 0.3270861121579579, 0.49180033283456404]
    covariance_nis_reference: 0.6895872172747952
    covariance_nis_state_share: 0.13339173939031695
    ekf2_constraint_variance: [3.114349536075164e-11, 1.4386815174973101e-11]
- model: EKF2
  integrator: rk45
  update_rate: 1000.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x100 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [1.351925776950478e-10, 4.743538768401904e-08, 0.049315258324124985, 172.63147158357236]
    velocity_noise_factors: [100.0, 1.0]
    alpha_rms_tuned_deg: 0.2021956032661782
    alpha_rms_widened_deg: 0.21173699907999402
    passes: 5
  S_f_ekf2: [1.351925776950478e-10, 4.743538768401904e-08, 0.049315258324124985, 172.63147158357236]
  S_h: [3.3483639553591376e-09, 4.040924952691342e-09]
  covariance_scale: [0.18543656188549004, 0.2254920673916276, 0.389090951304748, 0.18543656188549004,
    0.2254920673916276, 0.389090951304748]
  covariance_nis_reference: 0.4149898369188897
  covariance_nis_state_share: 0.07703016501302237
  ekf2_constraint_variance: [3.114349536075164e-11, 1.4386815174973101e-11]
  covariance_fit:
    model: EKF2
    integrator: rk45
    update_rate_hz: 1000.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 3.5580920413962756, eps_rms_um: 5.580635748797053,
      eps_dot_rms_um_s: 3.792995541122228, camera_eps_rms_um: 7.494716312652628, camera_raw_rms_um: 21.922445323832385,
      camera_noise_rms_um: 20.60152509813968}
    nis_mean_percentiles: {p5: 0.3370571150579622, p50: 0.4149898369188897, p95: 0.49161500891082044,
      p99: 0.5365869934495388}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.12126860639735253, 0.18631773681141836, 0.22698947161595515, 0.3914894761750581]
    - [0.07755449449546281, 0.18545114630970078, 0.22551763705011152, 0.3891311210373552]
    - [0.07703016501302237, 0.18543656188549004, 0.2254920673916276, 0.389090951304748]
    calibration_run_unscaled:
      coverage_q_x: 1.0
      coverage_q_y: 0.9978618772717553
      coverage_alpha: 0.9963651913619842
      nees_mean: 2.00258951033547
      nees_median: 1.440834196335413
      normalised_variance: [0.1912588689468357, 0.37304519083600685, 0.45990670983920606]
      consistency_samples: 4677
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9512508017960231
      coverage_q_y: 0.9518922386144965
      coverage_alpha: 0.9503955527047252
      nees_mean: 3.057967761273193
      nees_median: 2.4153789029787127
      normalised_variance: [0.9999999999997997, 0.9999999999975875, 0.9999999999850478]
      consistency_samples: 4677
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.407917043295526, q_y_dot: 0.39495189634332567, alpha_dot: 0.25626415306070566,
      camera_frame_s: 0.008333333000000387}
    covariance_scale: [0.18543656188549004, 0.2254920673916276, 0.389090951304748,
      0.18543656188549004, 0.2254920673916276, 0.389090951304748]
    covariance_nis_reference: 0.4149898369188897
    covariance_nis_state_share: 0.07703016501302237
    ekf2_constraint_variance: [3.114349536075164e-11, 1.4386815174973101e-11]
- model: EKF2
  integrator: rk45
  update_rate: 3200.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x10 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [4.275164682656276e-10, 4.743538768401904e-08, 0.004931525832412498, 172.63147158357236]
    velocity_noise_factors: [10.0, 1.0]
    alpha_rms_tuned_deg: 0.17068226448312207
    alpha_rms_widened_deg: 0.17241872166068253
    passes: 4
  S_f_ekf2: [4.275164682656276e-10, 4.743538768401904e-08, 0.004931525832412498, 172.63147158357236]
  S_h: [1.0714764657149247e-08, 1.2930959848612303e-08]
  covariance_scale: [0.5008647635203395, 0.5409591101745517, 0.6583306978819636, 0.5008647635203395,
    0.5409591101745517, 0.6583306978819636]
  covariance_nis_reference: 0.10161680891540768
  covariance_nis_state_share: 0.023038596422850305
  ekf2_constraint_variance: [3.1430768959197086e-11, 1.8512187426994246e-11]
  covariance_fit:
    model: EKF2
    integrator: rk45
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 3.423057580604083, eps_rms_um: 5.606315096317464,
      eps_dot_rms_um_s: 4.302579159875417, camera_eps_rms_um: 7.177564257123797, camera_raw_rms_um: 21.803682399501625,
      camera_noise_rms_um: 20.5884224143861}
    nis_mean_percentiles: {p5: 0.073617750129671, p50: 0.10161680891540768, p95: 0.14113272010136899,
      p99: 0.1612802103874761}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.03212333331222833, 0.5132184745346136, 0.5571694844504985, 0.6748737894068516]
    - [0.023617730403307606, 0.5018160423253336, 0.5422480394203417, 0.6596245830513735]
    - [0.023081004626357614, 0.5009353644016755, 0.5410550056195306, 0.6584268408609122]
    - [0.023038596422850305, 0.5008647635203395, 0.5409591101745517, 0.6583306978819636]
    calibration_run_unscaled:
      coverage_q_x: 0.9725694444444445
      coverage_q_y: 0.9701388888888889
      coverage_alpha: 0.96875
      nees_mean: 2.3413087980475513
      nees_median: 1.7401067122551817
      normalised_variance: [0.5785757787410791, 0.7801285397059778, 0.7981560117330735]
      consistency_samples: 2880
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9388888888888889
      coverage_q_y: 0.946875
      coverage_alpha: 0.9489583333333333
      nees_mean: 2.8606270463004533
      nees_median: 2.09222249097677
      normalised_variance: [0.9999999999999981, 0.999999999999787, 1.0000000000008722]
      consistency_samples: 2880
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.36190448773692424, q_y_dot: 0.2669588606896577, alpha_dot: 0.14074594116638622,
      camera_frame_s: 0.008333332999999499}
    covariance_scale: [0.5008647635203395, 0.5409591101745517, 0.6583306978819636,
      0.5008647635203395, 0.5409591101745517, 0.6583306978819636]
    covariance_nis_reference: 0.10161680891540768
    covariance_nis_state_share: 0.023038596422850305
    ekf2_constraint_variance: [3.1430768959197086e-11, 1.8512187426994246e-11]
- model: EKF2
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x100 (q_x_dot), x1 (alpha_dot)
  widening:
    S_f: [6.275083590166585e-10, 6.962562730197171e-08, 0.07238490005074358, 253.3883475588878]
    velocity_noise_factors: [100.0, 1.0]
    alpha_rms_tuned_deg: 0.3760867965119325
    alpha_rms_widened_deg: 0.35799232768432016
    passes: 5
  S_f_ekf2: [6.275083590166585e-10, 6.962562730197171e-08, 0.07238490005074358, 253.3883475588878]
  S_h: [1.2581698973205188e-07, 3.271302836304093e-08]
  covariance_scale: [0.30165233176652395, 0.33675864733549216, 0.6845147545044055,
    0.30165233176652395, 0.33675864733549216, 0.6845147545044055]
  covariance_nis_reference: 0.0179436315846781
  covariance_nis_state_share: 0.009251247193934428
  ekf2_constraint_variance: [4.061501131299174e-11, 7.59323914557007e-11]
  covariance_fit:
    model: EKF2
    integrator: rk45
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    constraint_error: {eps_mean_um: 4.002304944228948, eps_rms_um: 6.372990766743017,
      eps_dot_rms_um_s: 8.71391940837765, camera_eps_rms_um: null, camera_raw_rms_um: 20.096317529883724,
      camera_noise_rms_um: 20.456541483453798}
    nis_mean_percentiles: {p5: 0.008097300749377062, p50: 0.0179436315846781, p95: 0.03944207449252852,
      p99: 0.04998313161011564}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.007809734321700225, 0.29802764016621364, 0.330429913785513, 0.6761045117617912]
    - [0.009136763072578657, 0.3013851027962472, 0.3363009302138603, 0.6838994935020011]
    - [0.009243433606275053, 0.3016341965245347, 0.336727628821252, 0.684473024447629]
    - [0.009251247193934428, 0.30165233176652395, 0.33675864733549216, 0.6845147545044055]
    calibration_run_unscaled:
      coverage_q_x: 1.0
      coverage_q_y: 1.0
      coverage_alpha: 0.968503937007874
      nees_mean: 2.3939193331916564
      nees_median: 1.8607674214397756
      normalised_variance: [0.3539544451149121, 0.5422392829633146, 0.8090260768872791]
      consistency_samples: 254
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.952755905511811
      coverage_q_y: 0.9606299212598425
      coverage_alpha: 0.9448818897637795
      nees_mean: 2.839685062783261
      nees_median: 2.2630044771902043
      normalised_variance: [0.9999999999999957, 1.0000000000000004, 0.9999999999989665]
      consistency_samples: 254
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.36768720638994756, q_y_dot: 0.3400994117793985, alpha_dot: 0.20558540786525598,
      camera_frame_s: 0.008333333000001275}
    covariance_scale: [0.30165233176652395, 0.33675864733549216, 0.6845147545044055,
      0.30165233176652395, 0.33675864733549216, 0.6845147545044055]
    covariance_nis_reference: 0.0179436315846781
    covariance_nis_state_share: 0.009251247193934428
    ekf2_constraint_variance: [4.061501131299174e-11, 7.59323914557007e-11]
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
  origin: tuned, velocity noise widened x100 (q_x_dot), x100 (alpha_dot)
  widening:
    S_f: [1.0617289170847258e-09, 5.3978811451862495e-11, 7.331896243837994e-10, 0.03674917750888995,
      0.0006081590181356565, 96.84676973745327]
    velocity_noise_factors: [100.0, 100.0]
    alpha_rms_tuned_deg: 0.902736214062205
    alpha_rms_widened_deg: 0.7858978104197124
    passes: 7
  S_f_ekf3: [1.0617289170847258e-09, 5.3978811451862495e-11, 7.331896243837994e-10,
    0.03674917750888995, 0.0006081590181356565, 96.84676973745327]
  S_h: [6.87677333579895e-06, 2.856022612908824e-08]
  covariance_scale: [0.2757792421541765, 0.24940163339260712, 0.8650190232968076,
    0.2757792421541765, 0.24940163339260712, 0.8650190232968076]
  covariance_nis_reference: 0.01419733704336252
  covariance_nis_state_share: 0.006028480056361061
  covariance_fit:
    model: EKF3
    integrator: rk4
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.004976023928346521, p50: 0.01419733704336252, p95: 0.03593248746801303,
      p99: 0.049198058323159786}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.004858934964250484, 0.2701988666376616, 0.237604873642021, 0.8476801157327245]
    - [0.005838170575404232, 0.2749432612239747, 0.2476754235261643, 0.862438467445423]
    - [0.006003688333530086, 0.27567175303011376, 0.24918047259939008, 0.8646875518832405]
    - [0.006028480056361061, 0.2757792421541765, 0.24940163339260712, 0.8650190232968076]
    calibration_run_unscaled:
      coverage_q_x: 0.9960629921259843
      coverage_q_y: 0.9960629921259843
      coverage_alpha: 0.9566929133858267
      nees_mean: 2.62100277123068
      nees_median: 1.9712157129281076
      normalised_variance: [0.34966941021144426, 0.6180211317301241, 1.0446677994821245]
      consistency_samples: 254
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9409448818897638
      coverage_q_y: 0.9448818897637795
      coverage_alpha: 0.9566929133858267
      nees_mean: 3.2293118092652686
      nees_median: 2.490348682522283
      normalised_variance: [1.0000000000000004, 1.0000000000000007, 0.9999999999999997]
      consistency_samples: 254
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.2964170440125351, q_y_dot: -0.8462759567572204, alpha_dot: 0.07497205159535673,
      camera_frame_s: 0.008333333000001275}
    covariance_scale: [0.2757792421541765, 0.24940163339260712, 0.8650190232968076,
      0.2757792421541765, 0.24940163339260712, 0.8650190232968076]
    covariance_nis_reference: 0.01419733704336252
    covariance_nis_state_share: 0.006028480056361061
- model: EKF3
  integrator: rk45
  update_rate: 400.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x10 (q_x_dot), x1000 (alpha_dot)
  widening:
    S_f: [6.074468730397131e-10, 5.355756219248851e-11, 6.074468730397131e-08, 0.0007250226302712227,
      0.006074468730397131, 25.615822237947295]
    velocity_noise_factors: [10.0, 1000.0]
    alpha_rms_tuned_deg: 0.13473592287984804
    alpha_rms_widened_deg: 0.14047463008764982
    passes: 7
  S_f_ekf3: [6.074468730397131e-10, 5.355756219248851e-11, 6.074468730397131e-08,
    0.0007250226302712227, 0.006074468730397131, 25.615822237947295]
  S_h: [5.220187084663253e-09, 1.0446134157184423e-09]
  covariance_scale: [4.498398464419996, 4.696175206580565, 1.3110595955080255, 4.498398464419996,
    4.696175206580565, 1.3110595955080255]
  covariance_nis_reference: 0.7411597908502165
  covariance_nis_state_share: 0.041381456924123
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 400.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.5654728318981321, p50: 0.7411597908502165, p95: 0.8909346665038147,
      p99: 0.9925503316604064}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.04035771929709478, 4.49683080657258, 4.689304534507472, 1.3092172518673202]
    - [0.04132018724139894, 4.4983058631509385, 4.695770463846657, 1.310950975576942]
    - [0.041381456924123, 4.498398464419996, 4.696175206580565, 1.3110595955080255]
    calibration_run_unscaled:
      coverage_q_x: 0.7494120162497327
      coverage_q_y: 0.9200342099636519
      coverage_alpha: 0.935856318152662
      nees_mean: 5.875913854992054
      nees_median: 3.8026817427225863
      normalised_variance: [3.716272488722605, 1.3035576543673981, 1.1447315978559518]
      consistency_samples: 4677
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9283728886038058
      coverage_q_y: 0.9521060508873209
      coverage_alpha: 0.9499679281590764
      nees_mean: 2.9465127752823292
      nees_median: 2.123231935442697
      normalised_variance: [1.0000000000000009, 0.9999999999999873, 1.0000000000000744]
      consistency_samples: 4677
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.013313364893052423, q_y_dot: -0.002251638704109133,
      alpha_dot: 0.013179764127670725, camera_frame_s: 0.008333333000000387}
    covariance_scale: [4.498398464419996, 4.696175206580565, 1.3110595955080255, 4.498398464419996,
      4.696175206580565, 1.3110595955080255]
    covariance_nis_reference: 0.7411597908502165
    covariance_nis_state_share: 0.041381456924123
- model: EKF3
  integrator: rk45
  update_rate: 1000.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x1000 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [1.9209156763526226e-09, 5.355756219248851e-11, 6.074468730397131e-08, 0.07250226302712226,
      0.006074468730397131, 256.15822237947293]
    velocity_noise_factors: [1000.0, 10000.0]
    alpha_rms_tuned_deg: 0.24421303454526144
    alpha_rms_widened_deg: 0.2353137692006515
    passes: 9
  S_f_ekf3: [1.9209156763526226e-09, 5.355756219248851e-11, 6.074468730397131e-08,
    0.07250226302712226, 0.006074468730397131, 256.15822237947293]
  S_h: [1.305046771165813e-08, 2.6115335392961053e-09]
  covariance_scale: [0.12456803141075434, 0.18300331501756448, 0.363717141301059,
    0.12456803141075434, 0.18300331501756448, 0.363717141301059]
  covariance_nis_reference: 0.3222032707806271
  covariance_nis_state_share: 0.04456899121202152
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 1000.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.2315044118300721, p50: 0.3222032707806271, p95: 0.4040986739807281,
      p99: 0.4388259751469024}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.0941793876795059, 0.1263054343701882, 0.18845048109947513, 0.37393550823037913]
    - [0.04611815809928238, 0.12465778863553266, 0.18330352348165382, 0.3642568804821975]
    - [0.04464491355988669, 0.12457252243477634, 0.18301838631177175, 0.3637441787548235]
    - [0.04456899121202152, 0.12456803141075434, 0.18300331501756448, 0.363717141301059]
    calibration_run_unscaled:
      coverage_q_x: 1.0
      coverage_q_y: 0.9978618772717553
      coverage_alpha: 0.9972204404532821
      nees_mean: 1.8954655131650555
      nees_median: 1.3677150770212716
      normalised_variance: [0.13462082243367954, 0.3967397123244169, 0.48715860541394285]
      consistency_samples: 4677
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.930297199059226
      coverage_q_y: 0.949326491340603
      coverage_alpha: 0.951678426341672
      nees_mean: 3.318663398871309
      nees_median: 2.4987535904917726
      normalised_variance: [0.9999999999999912, 1.00000000000167, 0.9999999999999895]
      consistency_samples: 4677
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.388366110070526, q_y_dot: 0.10960423901862004, alpha_dot: 0.09699977488942345,
      camera_frame_s: 0.008333333000000387}
    covariance_scale: [0.12456803141075434, 0.18300331501756448, 0.363717141301059,
      0.12456803141075434, 0.18300331501756448, 0.363717141301059]
    covariance_nis_reference: 0.3222032707806271
    covariance_nis_state_share: 0.04456899121202152
- model: EKF3
  integrator: rk45
  update_rate: 3200.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x100 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [6.0744687303971314e-09, 5.355756219248851e-11, 6.074468730397131e-08, 0.007250226302712226,
      0.006074468730397131, 256.15822237947293]
    velocity_noise_factors: [100.0, 10000.0]
    alpha_rms_tuned_deg: 0.17623154680421824
    alpha_rms_widened_deg: 0.18160458117326353
    passes: 8
  S_f_ekf3: [6.0744687303971314e-09, 5.355756219248851e-11, 6.074468730397131e-08,
    0.007250226302712226, 0.006074468730397131, 256.15822237947293]
  S_h: [4.176149667730604e-08, 8.356907325747542e-09]
  covariance_scale: [0.7537146843880331, 0.9497018958359043, 0.5912240830478455, 0.7537146843880331,
    0.9497018958359043, 0.5912240830478455]
  covariance_nis_reference: 0.0768972626668729
  covariance_nis_state_share: 0.011998415343516106
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 3200.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.053671110378086445, p50: 0.0768972626668729, p95: 0.109767188333115,
      p99: 0.12658520377344865}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.021922200484022568, 0.77273280100025, 1.0081912502576922, 0.6208685469069968]
    - [0.01261045087260371, 0.7553449842986076, 0.9551178525168027, 0.5938585737087763]
    - [0.012048404345913671, 0.7538511720336377, 0.9501583348553508, 0.5914453212250768]
    - [0.011998415343516106, 0.7537146843880331, 0.9497018958359043, 0.5912240830478455]
    calibration_run_unscaled:
      coverage_q_x: 0.9513888888888888
      coverage_q_y: 0.9444444444444444
      coverage_alpha: 0.9746527777777778
      nees_mean: 2.6209630366552052
      nees_median: 1.8617722517396909
      normalised_variance: [0.8326948686925786, 1.0350922350899232, 0.7936466750216539]
      consistency_samples: 2880
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.9350694444444444
      coverage_q_y: 0.9465277777777777
      coverage_alpha: 0.9486111111111111
      nees_mean: 2.9620668048398993
      nees_median: 2.0601309105797148
      normalised_variance: [0.9999999999916312, 1.0000000000013913, 0.999999999999998]
      consistency_samples: 2880
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.06117355048041049, q_y_dot: -0.004356879416789488,
      alpha_dot: 0.018412885405190385, camera_frame_s: 0.008333332999999499}
    covariance_scale: [0.7537146843880331, 0.9497018958359043, 0.5912240830478455,
      0.7537146843880331, 0.9497018958359043, 0.5912240830478455]
    covariance_nis_reference: 0.0768972626668729
    covariance_nis_state_share: 0.011998415343516106
- model: EKF3
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  rk45_max_substeps: 512
  origin: tuned, velocity noise widened x100 (q_x_dot), x10000 (alpha_dot)
  widening:
    S_f: [2.7373134031655972e-09, 7.634658431085577e-11, 7.00151390353648e-08, 0.04437443879234327,
      0.0024142909799638092, 412.29824560843736]
    velocity_noise_factors: [100.0, 10000.0]
    alpha_rms_tuned_deg: 0.893865020990733
    alpha_rms_widened_deg: 0.7946421199681637
    passes: 8
  S_f_ekf3: [2.7373134031655972e-09, 7.634658431085577e-11, 7.00151390353648e-08,
    0.04437443879234327, 0.0024142909799638092, 412.29824560843736]
  S_h: [2.0447835979856524e-06, 1.5693164394074918e-08]
  covariance_scale: [0.195456086454382, 0.22069380501552424, 1.0922268426474446, 0.195456086454382,
    0.22069380501552424, 1.0922268426474446]
  covariance_nis_reference: 0.02167823895554779
  covariance_nis_state_share: 0.016231635691627572
  covariance_fit:
    model: EKF3
    integrator: rk45
    update_rate_hz: 25600.0
    recoveries: 0
    camera_noise_std: [2.0e-05, 2.0e-05, 0.0015]
    nis_mean_percentiles: {p5: 0.008096637493128632, p50: 0.02167823895554779, p95: 0.05289994331762641,
      p99: 0.07062629798750586}
    scale_notes: {q_x: ok, q_y: ok, alpha: ok}
    iterations:
    - [0.00830135700968528, 0.1831675223983925, 0.19438945846508945, 1.0249026100870913]
    - [0.015523537513694296, 0.19464123581027745, 0.21909251046115402, 1.0879505536011065]
    - [0.016169088282478365, 0.19538565620259124, 0.22055615739570622, 1.0918582200177933]
    - [0.016231635691627572, 0.195456086454382, 0.22069380501552424, 1.0922268426474446]
    calibration_run_unscaled:
      coverage_q_x: 1.0
      coverage_q_y: 0.9960629921259843
      coverage_alpha: 0.937007874015748
      nees_mean: 2.9528688807039307
      nees_median: 2.1607682646438793
      normalised_variance: [0.23804166230954454, 0.5418757074411635, 1.213799192853835]
      consistency_samples: 254
      covariance_not_pd: 0
    calibration_run_fitted:
      coverage_q_x: 0.952755905511811
      coverage_q_y: 0.9448818897637795
      coverage_alpha: 0.952755905511811
      nees_mean: 3.387589589370534
      nees_median: 2.664761591652667
      normalised_variance: [0.9999999999999994, 1.0000000000000002, 1.0000000000024354]
      consistency_samples: 254
      covariance_not_pd: 0
    velocity_check: {q_x_dot: 0.5140684023443101, q_y_dot: -0.3289413087630398, alpha_dot: 0.08884226304116101,
      camera_frame_s: 0.008333333000001275}
    covariance_scale: [0.195456086454382, 0.22069380501552424, 1.0922268426474446,
      0.195456086454382, 0.22069380501552424, 1.0922268426474446]
    covariance_nis_reference: 0.02167823895554779
    covariance_nis_state_share: 0.016231635691627572
