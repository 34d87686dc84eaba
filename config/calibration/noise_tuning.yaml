# Tuned estimator noise per configuration (calibrate step 5). S_f: diagonal of the
# process noise of the model's states [SI^2/s]; S_h: measurement noise [m^2];
# rms_error on the calibration window (mm, mm, deg). diverged: no usable tuning.
calibration: {bag: sine, bag_sha256: ab3b37704e7b61959aa628064ac8ffd95ede664d0702cb0427879068f35dc7f8,
  date: '2026-12-14T02:08:43+00:00', platform_file: platform_identified.yaml}
configurations:
- model: EKF2
  integrator: fwe
  update_rate: 400.0
  diverged: true
  S_f_ekf2: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
  S_h: [8.593652081112863e-10, 8.593652081112863e-10]
  ekf2_d_y: 0.0
  rms_error: {q_x_mm: 16.946317245832194, q_y_mm: 4.7988803920816645, alpha_deg: 9.729862397764393}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
    in 100 steps: covariance not positive definite)'
- model: EKF2
  integrator: fwe
  update_rate: 1000.0
  diverged: true
  S_f_ekf2: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
  S_h: [2.148413020278215e-09, 2.148413020278215e-09]
  ekf2_d_y: 0.0
  rms_error: {q_x_mm: 16.97016775356862, q_y_mm: 4.791713329408839, alpha_deg: 9.287092842782707}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (125 recoveries
    in 250 steps: covariance not positive definite)'
- model: EKF2
  integrator: fwe
  update_rate: 3200.0
  diverged: false
  S_f_ekf2: [4.5022804649911945e-08, 3.167604413907986e-05, 0.0022611474382575932,
    637.7409196006128]
  S_h: [3.346378029018755e-08, 6.146059699242626e-08]
  ekf2_d_y: 0.0
  rms_error: {q_x_mm: 0.08651609637719357, q_y_mm: 0.02415027494447655, alpha_deg: 0.13932440843971103}
  evaluations: 63
  message: ''
- model: EKF2
  integrator: fwe
  update_rate: 25600.0
  diverged: false
  S_f_ekf2: [3.875811489965269e-08, 2.515087015962649e-05, 0.007633124238426796, 1384.677607573839]
  S_h: [3.9693202918220997e-07, 1.4420316319658022e-07]
  ekf2_d_y: 0.0
  rms_error: {q_x_mm: 0.2585832143355148, q_y_mm: 0.03566338810120965, alpha_deg: 0.23968953795257644}
  evaluations: 32
  message: ''
- model: EKF2
  integrator: rk4
  update_rate: 400.0
  diverged: false
  S_f_ekf2: [2.16184151155923e-10, 1.2275991113961718e-08, 0.0007660290987332559,
    157.0021922131896]
  S_h: [1.4320379642028831e-09, 2.2655923199357887e-09]
  ekf2_d_y: 0.0
  rms_error: {q_x_mm: 0.08676583732136653, q_y_mm: 0.024036782367134895, alpha_deg: 0.1420511316489884}
  evaluations: 40
  message: ''
- model: EKF2
  integrator: rk4
  update_rate: 1000.0
  diverged: false
  S_f_ekf2: [2.404500527199749e-10, 1.8969103498564882e-08, 0.0007313134973763891,
    177.0708318936576]
  S_h: [4.022243245213764e-09, 5.496400640141255e-09]
  ekf2_d_y: 0.0
  rms_error: {q_x_mm: 0.08560592127066974, q_y_mm: 0.023866772216923862, alpha_deg: 0.13690020184644286}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk4
  update_rate: 3200.0
  diverged: false
  S_f_ekf2: [1.9645780741776208e-10, 2.3324550351122362e-08, 0.0007763727907038406,
    199.0831931086976]
  S_h: [1.3720109257153968e-08, 1.8874868841370316e-08]
  ekf2_d_y: 0.0
  rms_error: {q_x_mm: 0.08601115921336237, q_y_mm: 0.023897760781922062, alpha_deg: 0.13756902302350194}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk4
  update_rate: 25600.0
  diverged: false
  S_f_ekf2: [3.5575974889836964e-10, 1.3230783744668208e-08, 0.012429678088478153,
    124.74316681733765]
  S_h: [1.6021887382232484e-07, 5.596338439030918e-08]
  ekf2_d_y: 0.0
  rms_error: {q_x_mm: 0.24172566130039763, q_y_mm: 0.03485283693833059, alpha_deg: 0.2407913579708736}
  evaluations: 26
  message: ''
- model: EKF2
  integrator: rk45
  update_rate: 400.0
  diverged: false
  S_f_ekf2: [2.1544346900318779e-10, 2.1544346900318866e-08, 0.00021544346900318823,
    100.0]
  S_h: [1.8514462157614194e-09, 1.8514462157614194e-09]
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  rms_error: {q_x_mm: 0.08963762957395068, q_y_mm: 0.02397250178385998, alpha_deg: 0.14311032482029026}
  evaluations: 15
  message: ''
- model: EKF2
  integrator: rk45
  update_rate: 1000.0
  diverged: false
  S_f_ekf2: [1.351925776950478e-10, 4.743538768401904e-08, 0.0004931525832412498,
    172.63147158357236]
  S_h: [3.3483639553591376e-09, 4.040924952691342e-09]
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  rms_error: {q_x_mm: 0.08647289025554383, q_y_mm: 0.02382386478671745, alpha_deg: 0.13688908176196726}
  evaluations: 31
  message: ''
- model: EKF2
  integrator: rk45
  update_rate: 3200.0
  diverged: false
  S_f_ekf2: [4.275164682656276e-10, 4.743538768401904e-08, 0.0004931525832412498,
    172.63147158357236]
  S_h: [1.0714764657149247e-08, 1.2930959848612303e-08]
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  rms_error: {q_x_mm: 0.08680908688395726, q_y_mm: 0.023851890255361698, alpha_deg: 0.13752909828793625}
  evaluations: 18
  message: ''
- model: EKF2
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  S_f_ekf2: [6.275083590166585e-10, 6.962562730197171e-08, 0.0007238490005074358,
    253.3883475588878]
  S_h: [1.2581698973205188e-07, 3.271302836304093e-08]
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  rms_error: {q_x_mm: 0.2613061722270154, q_y_mm: 0.03593912105119303, alpha_deg: 0.2424344546908436}
  evaluations: 11
  message: ''
- model: EKF3
  integrator: fwe
  update_rate: 400.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [8.593652081112863e-10, 8.593652081112863e-10]
  rms_error: {q_x_mm: 16.946317245832194, q_y_mm: 4.7980708298395776, alpha_deg: 9.729862397764393}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
    in 100 steps: covariance not positive definite)'
- model: EKF3
  integrator: fwe
  update_rate: 1000.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [2.148413020278215e-09, 2.148413020278215e-09]
  rms_error: {q_x_mm: 16.89308422079014, q_y_mm: 4.762154031950763, alpha_deg: 9.300425970584005}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (250 recoveries
    in 250 steps: covariance not positive definite)'
- model: EKF3
  integrator: fwe
  update_rate: 3200.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [6.8749216648902935e-09, 6.8749216648902935e-09]
  rms_error: {q_x_mm: 16.95623936320575, q_y_mm: 4.7806116496764535, alpha_deg: 9.276826766838466}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (800 recoveries
    in 800 steps: covariance not positive definite)'
- model: EKF3
  integrator: fwe
  update_rate: 25600.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [5.499937331912237e-08, 5.499937331912237e-08]
  rms_error: {q_x_mm: 15.060740101972984, q_y_mm: 4.825696327954892, alpha_deg: 9.2720236400654}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (6400 recoveries
    in 6400 steps: covariance not positive definite)'
- model: EKF3
  integrator: rk4
  update_rate: 400.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [8.593652081112863e-10, 8.593652081112863e-10]
  rms_error: {q_x_mm: 16.946317245832194, q_y_mm: 4.7980708298395776, alpha_deg: 9.729862397764393}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
    in 100 steps: covariance not positive definite)'
- model: EKF3
  integrator: rk4
  update_rate: 1000.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [2.148413020278215e-09, 2.148413020278215e-09]
  rms_error: {q_x_mm: 16.89308422079014, q_y_mm: 4.762154031950763, alpha_deg: 9.300425970584005}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (250 recoveries
    in 250 steps: covariance not positive definite)'
- model: EKF3
  integrator: rk4
  update_rate: 3200.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [6.8749216648902935e-09, 6.8749216648902935e-09]
  rms_error: {q_x_mm: 16.95623936320575, q_y_mm: 4.7806116496764535, alpha_deg: 9.276826766838466}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (800 recoveries
    in 800 steps: covariance not positive definite)'
- model: EKF3
  integrator: rk4
  update_rate: 25600.0
  diverged: false
  S_f_ekf3: [1.0617289170847258e-09, 5.3978811451862495e-11, 7.331896243837994e-10,
    0.00036749177508889954, 0.0006081590181356565, 0.9684676973745328]
  S_h: [6.87677333579895e-06, 2.856022612908824e-08]
  rms_error: {q_x_mm: 0.1512795054467362, q_y_mm: 0.023530209366767998, alpha_deg: 0.15527687600721227}
  evaluations: 37
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 400.0
  diverged: false
  S_f_ekf3: [6.074468730397131e-10, 5.355756219248851e-11, 6.074468730397131e-08,
    7.250226302712226e-05, 0.006074468730397131, 0.025615822237947294]
  S_h: [5.220187084663253e-09, 1.0446134157184423e-09]
  rk45_max_substeps: 512
  rms_error: {q_x_mm: 0.06687282217423461, q_y_mm: 0.020771009322835116, alpha_deg: 0.09668045726334297}
  evaluations: 42
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 1000.0
  diverged: false
  S_f_ekf3: [1.9209156763526226e-09, 5.355756219248851e-11, 6.074468730397131e-08,
    7.250226302712226e-05, 0.006074468730397131, 0.025615822237947294]
  S_h: [1.305046771165813e-08, 2.6115335392961053e-09]
  rk45_max_substeps: 512
  rms_error: {q_x_mm: 0.06650934194280854, q_y_mm: 0.02078378988043525, alpha_deg: 0.09554055110715153}
  evaluations: 17
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 3200.0
  diverged: false
  S_f_ekf3: [6.0744687303971314e-09, 5.355756219248851e-11, 6.074468730397131e-08,
    7.250226302712226e-05, 0.006074468730397131, 0.025615822237947294]
  S_h: [4.176149667730604e-08, 8.356907325747542e-09]
  rk45_max_substeps: 512
  rms_error: {q_x_mm: 0.06650735440405195, q_y_mm: 0.02078431444862093, alpha_deg: 0.09551643015283412}
  evaluations: 13
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  S_f_ekf3: [2.7373134031655972e-09, 7.634658431085577e-11, 7.00151390353648e-08,
    0.00044374438792343273, 0.0024142909799638092, 0.04122982456084374]
  S_h: [2.0447835979856524e-06, 1.5693164394074918e-08]
  rk45_max_substeps: 512
  rms_error: {q_x_mm: 0.1513014135600565, q_y_mm: 0.02367844917754626, alpha_deg: 0.158177261825329}
  evaluations: 28
  message: ''
